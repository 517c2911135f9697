// Issue 27's small things and its no-hang cases, through the Lua API: a file name with a NUL
// byte, a list with a hole past its length, an image name that is only an extension,
// tolerances below what the integrators can give, a recursion through hoplab's callbacks, and
// the debug library rewriting every upvalue of hoplab's functions.
#include <chrono>
#include <filesystem>

#include "lua_fixture.hpp"

namespace hoplab::lua {
namespace {

namespace fs = std::filesystem;

class InputEdgesTest : public LuaTest {
 protected:
  InputEdgesTest() {
    out_ = fs::temp_directory_path() /
           ("hoplab-edges-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(out_);
    runtime_.context().out_dir = out_;
  }
  ~InputEdgesTest() override { fs::remove_all(out_); }
  fs::path out_;
};

TEST_F(InputEdgesTest, AFileNameWithANulByteIsRefusedNotCut) {
  // Issue 27: tr:csv('n\0b.csv') wrote "n" and said so; a checkpoint path was cut silently.
  EXPECT_EQ(error_of("local tr = hop.trace{columns = {'t'}} tr:push{1} tr:csv('n\\0b.csv')"),
            "test:1: trace:csv: path must be a file name without NUL bytes, got \"n\\0b.csv\"");
  EXPECT_EQ(error_of("hop.map{n = 2, fn = function(i) return {v = i} end, checkpoint = 'a\\0b'}"),
            "test:1: hop.map: checkpoint must be a file name without NUL bytes, got \"a\\0b\"");
  EXPECT_FALSE(fs::exists(out_ / "n"));
  EXPECT_FALSE(fs::exists(out_ / "a"));
}

TEST_F(InputEdgesTest, AListWithAHolePastItsLengthIsRefusedNotCut) {
  // {0.3, 0.35, 0.4} with [5] = 0.5 has length 3: the sweep ran 3 alphas and dropped the 0.5.
  EXPECT_EQ(eval("local a = {0.3, 0.35, 0.4} a[5] = 0.5 return #a"), "3");
  EXPECT_EQ(error_of("local a = {0.3, 0.35, 0.4} a[5] = 0.5 "
                     "hop.sweep{model = hop.slip{}, alpha = a, E = 35, y = {0.5, 0.6}}"),
            "test:1: hop.sweep: alpha must be a list without holes, got nil at [4] before an "
            "entry at [5]");
  EXPECT_EQ(error_of("local c = {'t', 'y', 'z'} c[5] = 'w' hop.trace{columns = c}"),
            "test:1: hop.trace: columns must be a list without holes, got nil at [4] before an "
            "entry at [5]");
}

TEST_F(InputEdgesTest, AnImageNameThatIsOnlyAnExtensionIsRefused) {
  // Issue 27: out = ".svg" (a hidden file without an extension) said "the disk may be full".
  EXPECT_EQ(error_of("hop.plot{trace = hop.trace{columns = {'t', 'y'}, data = {t = {0, 1}, "
                     "y = {1, 2}}}, y = 'y', out = '.svg'}"),
            "test:1: hop.plot: out must be a file name ending in .png, .svg or .pdf, got " +
                ("\"" + (out_ / ".svg").string() + "\"").substr(0, 57) + "...");
}

TEST_F(InputEdgesTest, TolerancesBelowWhatTheIntegratorsGiveAreRefused) {
  // Issue 27: rtol = 1e-300 was accepted and every step then "diverged"; CVODE takes 1e-15.
  EXPECT_EQ(error_of("hop.slip{rtol = 1e-300}"),
            "test:1: hop.slip: rtol must be in (1e-15, 0.01), got 1e-300");
  EXPECT_EQ(error_of("hop.slipic{atol = 1e-16}"),
            "test:1: hop.slipic: atol must be in (1e-15, 0.01), got 1e-16");
  EXPECT_EQ(eval("return hop.slip{integrator = 'cvode', rtol = 2e-15, atol = 2e-15}:step{"
                 "y = 0.5, vx = 2.5, alpha = 0.42}.ok"),
            "true");
}

TEST_F(InputEdgesTest, ARecursionThroughCallbacksIsAStackErrorWithItsLocation) {
  // A sweep whose terrain function runs the same sweep, without end: Lua's C stack limit ends
  // it with an error that names the line, in well under a second.
  const auto start = std::chrono::steady_clock::now();
  const std::string error = eval(R"(local function f(d)
      return hop.sweep{model = hop.slip{terrain = function(x) f(d + 1) return 0 end},
                       alpha = 0.42, E = 35, y = {0.5, 0.6}, progress = false}
    end
    f(0))");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 20);
  EXPECT_NE(error.find("stack overflow"), std::string::npos) << error.substr(0, 300);
  EXPECT_EQ(error.rfind("ERROR: test:2: hop.sweep: ", 0), 0u) << error.substr(0, 300);
  EXPECT_LT(error.size(), 3000u) << error.size();  // not one prefix per level (was 30 kB)
}

TEST_F(InputEdgesTest, RewritingTheUpvaluesOfEveryHoplabFunctionCannotDeadlockIt) {
  // Issue 27: debug.setupvalue on every hop function hung. Each upvalue becomes a table whose
  // every index loops; the calls still finish (hoplab's C functions keep their own names).
  EXPECT_EQ(eval(R"(
    local trap = setmetatable({}, {__index = function() while true do end end})
    local rewritten, seen = 0, {}
    local function rewrite(t)
      if seen[t] then return end
      seen[t] = true
      for _, v in pairs(t) do
        if type(v) == 'function' then
          for i = 1, 10 do
            if not debug.getupvalue(v, i) then break end
            debug.setupvalue(v, i, trap)
            rewritten = rewritten + 1
          end
        elseif type(v) == 'table' then rewrite(v) end
      end
    end
    rewrite(hop)
    rewrite(debug.getmetatable(hop.trace{columns = {'t'}}))
    rewrite(debug.getmetatable(hop.slip{}))
    local tr = hop.trace{columns = {'t', 'y'}}
    tr:push{1, 2}
    local ok = hop.slip{}:step{y = 0.5, vx = 2.5, alpha = 0.42}.ok
    local sweep = hop.sweep{model = hop.slip{}, alpha = 0.42, E = 35, y = {0.5, 0.6},
                            progress = false}
    return rewritten > 20 and #tr == 1 and ok and #sweep == 1)"),
            "true");
}

TEST_F(InputEdgesTest, LargestStableSpeedTakesPositiveEnergiesOnly) {
  // Issue 27: E <= 0 was accepted (no apex has it).
  EXPECT_EQ(error_of("hop.largest_stable_speed{model = hop.slip{}, E = 0, alpha_min = 0, "
                     "alpha_max = 0.5}"),
            "test:1: hop.largest_stable_speed: E must be > 0, got 0");
  EXPECT_EQ(error_of("hop.largest_stable_speed{model = hop.slip{}, E = {35, -1}, alpha_min = 0, "
                     "alpha_max = 0.5}"),
            "test:1: hop.largest_stable_speed: E[2] must be > 0, got -1");
}

TEST_F(InputEdgesTest, ASlipicLegOfMoreThanAMillionKilogramsIsRefused) {
  // Issue 27: body_mass = 1e308 overflowed the energies: "dE must be >= -loss (nan J ...)".
  EXPECT_EQ(error_of("hop.slipic{leg = hop.leg{body_mass = 1e308}}"),
            "test:1: hop.slipic: body_mass must be <= 1e6 kg (SLIPic), got 1e308");
  EXPECT_EQ(eval("return hop.slipic{leg = hop.leg{body_mass = 1e6}}:step{y = 0.5, vx = 2.5, "
                 "alpha = hop.deg(18.5)}.failure"),
            "no_apex");
}

}  // namespace
}  // namespace hoplab::lua
