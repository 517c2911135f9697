// Two writers of the same CSV (issue 27: 9 of 150 rounds left 7 rows against "rows": 200).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "hoplab/core/csv.hpp"

namespace hoplab {
namespace {

namespace fs = std::filesystem;

class ConcurrentWritersTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/hoplab-writers-XXXXXX";
    dir_ = mkdtemp(pattern);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

Trace rows(int n) {
  Trace trace({"t"});
  for (int i = 0; i < n; ++i) trace.push({double(i)});
  return trace;
}

int csv_rows(const std::string& path) {
  std::ifstream in(path);
  int lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  return lines - 1;  // the header
}

int sidecar_rows(const std::string& path) {
  std::ifstream in(path + ".json");
  return nlohmann::json::parse(in)["rows"].get<int>();
}

TEST_F(ConcurrentWritersTest, TwoWritersLeaveAMatchingPair) {
  const std::string path = (dir_ / "a.csv").string();
  const Trace small = rows(7), large = rows(200);
  for (int round = 0; round < 150; ++round) {
    std::atomic<int> ready{0};
    auto writer = [&](const Trace& trace) {
      ++ready;
      while (ready < 2) {
      }
      write_csv(trace, path, {"test"});
    };
    std::thread a(writer, std::cref(small)), b(writer, std::cref(large));
    a.join();
    b.join();
    const int n = csv_rows(path);
    ASSERT_TRUE(n == 7 || n == 200) << n;
    ASSERT_EQ(sidecar_rows(path), n) << "round " << round;
  }
}

TEST_F(ConcurrentWritersTest, ARenameWaitsWhileAnotherWriterHoldsTheFolder) {
  const std::string path = (dir_ / "b.csv").string();
  const int folder = open(dir_.c_str(), O_RDONLY | O_DIRECTORY);
  ASSERT_GE(folder, 0);
  ASSERT_EQ(flock(folder, LOCK_EX), 0);
  std::thread writer([&] { write_csv(rows(3), path, {"test"}); });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_FALSE(fs::exists(path));  // the other writer's group is not finished yet
  close(folder);                   // releases the lock
  writer.join();
  EXPECT_EQ(csv_rows(path), 3);
  EXPECT_EQ(sidecar_rows(path), 3);
}

}  // namespace
}  // namespace hoplab
