// Studies under a memory limit (ulimit -v), issue 27: a viability map larger than the memory
// there is fails at once naming its size (it computed every cell first, for many minutes), and
// a sweep whose results outgrow the limit ends with "out of memory", not "std::bad_alloc".
// ASan reserves terabytes of address space, so these run in builds without it.
#include <chrono>

#include "cli_fixture.hpp"

namespace hoplab::test {
namespace {

using MemoryLimitTest = CliTest;

#if defined(__SANITIZE_ADDRESS__)  // GCC; clang has __has_feature
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
constexpr bool kAddressSanitizer = __has_feature(address_sanitizer);
#else
constexpr bool kAddressSanitizer = false;
#endif

ProcessResult limited(int kib, const std::string& chunk) {
  ProcessOptions options;
  options.program = "/bin/sh";
  return run_hoplab(
      {"-c", "ulimit -v " + std::to_string(kib) + "; exec " HOPLAB_EXE " -e \"$0\"", chunk},
      options);
}

TEST_F(MemoryLimitTest, AViabilityMapLargerThanTheMemoryFailsAtOnceNamingItsSize) {
  if (kAddressSanitizer) GTEST_SKIP() << "ASan and ulimit -v do not mix";
  const auto start = std::chrono::steady_clock::now();
  auto result = limited(1000000,
                        "hop.viability{model = hop.slip{}, state = {y = hop.range(0.35, "
                        "0.6, 7900)}, E = 35, action = {alpha = hop.range(0.3, 0.5, "
                        "7900)}, progress = false}");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 20);
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_TRUE(Contains(result.err,
                       "hop.viability: out of memory: the map of 62410000 "
                       "transitions with its rows needs 6.74 GiB"));
}

TEST_F(MemoryLimitTest, ASweepThatOutgrowsTheLimitEndsOutOfMemory) {
  if (kAddressSanitizer) GTEST_SKIP() << "ASan and ulimit -v do not mix";
  auto result = limited(130000,
                        "hop.sweep{model = hop.slip{}, alpha = hop.range(0.3, 0.5, 1000), "
                        "k = hop.range(3000, 6000, 1000), E = 35, y = hop.range(0.28, "
                        "0.6, 2), progress = false}");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_TRUE(Contains(result.err, "hop.sweep: "));
  EXPECT_TRUE(Contains(result.err, "out of memory"));
  EXPECT_FALSE(Contains(result.err, "bad_alloc"));
}

}  // namespace
}  // namespace hoplab::test
