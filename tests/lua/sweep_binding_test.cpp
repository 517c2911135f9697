// hop.range, hop.sweep and hop.plot from Lua: results, Ctrl-C, and errors naming the parameter.
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <thread>

#include "hoplab/core/interrupt.hpp"
#include "lua_fixture.hpp"

namespace hoplab::lua {
namespace {

using SweepBindingTest = LuaTest;

TEST_F(SweepBindingTest, RangeHasEvenlySpacedValuesWithExactEnds) {
  EXPECT_EQ(eval("local r = hop.range(0, 1, 5) return #r .. ' ' .. r[2] .. ' ' .. r[5]"),
            "5 0.25 1.0");
  Results ends = results("local r = hop.range(0.1, 0.7, 7) return {first = r[1], last = r[7]}");
  EXPECT_EQ(ends.num("first"), 0.1);
  EXPECT_EQ(ends.num("last"), 0.7);
  EXPECT_EQ(eval("local r = hop.range(3, 1, 3) return r[2]"), "2.0");
  EXPECT_EQ(error_of("hop.range(0, 1, 1)"),
            "test:1: hop.range: n must be a whole number in [2, 1e7], got 1");
  EXPECT_EQ(error_of("hop.range(0, 1, 2.5)"),
            "test:1: hop.range: n must be a whole number in [2, 1e7], got 2.5");
  EXPECT_EQ(error_of("hop.range(0, 0/0, 3)"), "test:1: hop.range: b must be finite, got nan");
}

// The Lua result against the model methods called cell by cell.
TEST_F(SweepBindingTest, RowsMatchTheModelsBasinPerCellAndKneesAreLabelled) {
  Results r = results(R"(
    local m = hop.slipic{}
    local y = hop.range(0.25, 0.6, 71)
    local tr = hop.sweep{model = m, knee = {"forward", "backward"}, alpha = hop.deg(11),
                         k = {4000, 6000}, E = 35, y = y, workers = 2}
    local knee, k, stable, lower = tr:column("knee"), tr:column("k"), tr:column("stable"),
                                   tr:column("basin_lower")
    local checked = 0
    for _, name in ipairs{"forward", "backward"} do
      local single = hop.slipic{leg = hop.leg{knee = name}}
      for _, kk in ipairs{4000, 6000} do
        local basins = single:basin{alpha = hop.deg(11), k = kk, E = 35, y_min = 0.25,
                                    y_max = 0.6, n = 71}
        local rows = {}
        for r = 1, #tr do
          if knee[r] == (name == "forward" and 0 or 1) and k[r] == kk and stable[r] == 1 then
            rows[#rows + 1] = lower[r]
          end
        end
        assert(#rows == #basins, name .. " " .. kk .. ": " .. #rows .. " vs " .. #basins)
        for i, b in ipairs(basins) do
          assert(rows[i] == b.lower, name .. " " .. kk)
          checked = checked + 1
        end
      end
    end
    return {checked = checked}
  )");
  EXPECT_GE(r.num("checked"), 2);  // the cells with a stable point, each basin edge the same
}

TEST_F(SweepBindingTest, BadInputNamesTheParameter) {
  const std::string base = "hop.sweep{model = hop.slip{}, alpha = hop.range(0.2, 0.3, 3), E = 35";
  EXPECT_EQ(error_of(base + ", knee = {'forward'}}"),
            "test:1: hop.sweep: knee must be used with a SLIPic model (hop.slipic), got a slip "
            "model");
  EXPECT_EQ(error_of("hop.sweep{model = hop.slipic{}, alpha = 0.2, E = 35, knee = {'sideways'}}"),
            "test:1: hop.sweep: knee[1] must be \"forward\" or \"backward\", got \"sideways\"");
  EXPECT_NE(error_of(base + ", kk = {1, 2}}").find("hop.sweep: unknown option kk"),
            std::string::npos);
  EXPECT_EQ(error_of(base + ", k = {4000, 'x'}}"),
            "test:1: hop.sweep: k[2] must be a number, got \"x\"");
  EXPECT_EQ(error_of(base + ", k = {}}"),
            "test:1: hop.sweep: k must be a non-empty list, got an empty one");
  EXPECT_EQ(error_of(base + ", y = {0.3, 0.35, 0.5}}"),
            "test:1: hop.sweep: y must be evenly spaced ascending heights (hop.range(y_min, "
            "y_max, n)), got {0.3, ..., 0.5} (3 values)");
  EXPECT_EQ(error_of(base + ", alpha = hop.range(0, 2, 3)}"),
            "test:1: hop.sweep: alpha[3] must be in (-pi/2, pi/2), got 2");
  EXPECT_EQ(error_of(base + ", workers = 0}"),
            "test:1: hop.sweep: workers must be a whole number in [1, 1024], got 0");
  EXPECT_EQ(error_of("hop.sweep{alpha = 0.2, E = 35}"),
            "test:1: hop.sweep: model must be a hopping model, got nil");
  EXPECT_EQ(error_of(base + ", workers = 2, threads = 2}"),
            "test:1: hop.sweep: threads must be left out when workers is given (the same option), "
            "got 2");
}

TEST_F(SweepBindingTest, ThreadsIsTheEarlierNameOfWorkers) {
  // Scripts written for threads= (0: every core) keep working, with the same rows.
  Results r = results(R"(
    local function rows(extra)
      local o = {model = hop.slip{}, alpha = hop.range(0.35, 0.45, 3), E = 35,
                 y = hop.range(0.3, 0.6, 20), basins = false}
      for k, v in pairs(extra) do o[k] = v end
      local tr = hop.sweep(o)
      local ys = tr:column("y")
      return #tr, ys[#ys]
    end
    local n1, y1 = rows{workers = 1}
    local n0, y0 = rows{threads = 0}
    local n2, y2 = rows{threads = 2}
    return {n1 = n1, n0 = n0, n2 = n2, same0 = y0 == y1 or (y0 ~= y0 and y1 ~= y1),
            same2 = y2 == y1 or (y2 ~= y2 and y1 ~= y1)})");
  EXPECT_GT(r.num("n1"), 0);
  EXPECT_EQ(r.num("n0"), r.num("n1"));
  EXPECT_EQ(r.num("n2"), r.num("n1"));
  EXPECT_TRUE(r.flag("same0"));
  EXPECT_TRUE(r.flag("same2"));
}

TEST_F(SweepBindingTest, ProgressTrueDrawsOnAPipe) {
  testing::internal::CaptureStderr();
  std::string result = eval(
      "return #hop.sweep{model = hop.slip{}, alpha = hop.range(0.3, 0.4, 40), E = 35, "
      "progress = true}");
  std::string drawn = testing::internal::GetCapturedStderr();
  EXPECT_GE(std::stoi(result), 40);  // a row per cell at least
  EXPECT_NE(drawn.find("hop.sweep ["), std::string::npos) << drawn;
  EXPECT_NE(drawn.find("100%  40/40"), std::string::npos) << drawn;

  testing::internal::CaptureStderr();
  eval("hop.sweep{model = hop.slip{}, alpha = 0.3, E = 35}");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");  // not a terminal, not asked
}

// Without basins the rows are the same fixed points, without the basin columns; a coarser
// basin_tolerance moves each basin edge by less than that tolerance.
TEST_F(SweepBindingTest, FixedPointsOnlyAndACoarserBasinTolerance) {
  Results r = results(R"(
    local base = {model = hop.slipic{}, alpha = {hop.deg(13), hop.deg(15)}, k = {4000, 6000},
                  E = 35, y = hop.range(0.27, 0.6, 40)}
    local full = hop.sweep(base)
    base.basins = false
    local points = hop.sweep(base)
    base.basins, base.basin_tolerance = true, 1e-4
    local coarse = hop.sweep(base)
    local same, worst, stable = #points == #full, 0, 0
    for i = 1, math.min(#points, #full) do
      local a, b = points:column("y")[i], full:column("y")[i]
      same = same and (a == b or (a ~= a and b ~= b))
      if full:column("stable")[i] == 1 then
        stable = stable + 1
        for _, edge in ipairs{"basin_lower", "basin_upper"} do
          worst = math.max(worst, math.abs(coarse:column(edge)[i] - full:column(edge)[i]))
        end
      end
    end
    return {same = same, columns = table.concat(points:columns(), ","), worst = worst,
            stable = stable})");
  EXPECT_TRUE(r.flag("same"));
  EXPECT_EQ(r.str("columns"), "alpha,k,E,y,vx,slope,stable,n_fixed");
  EXPECT_GT(r.num("stable"), 0);
  EXPECT_LT(r.num("worst"), 1e-4);
  EXPECT_EQ(error_of("hop.sweep{model = hop.slip{}, alpha = 0.3, E = 35, basin_tolerance = 0}"),
            "test:1: hop.sweep: basin_tolerance must be >= 1e-12, got 0");
  // Below the heights' resolution the bisection never ended (issue 27: 1e-17 hung).
  EXPECT_EQ(error_of("hop.sweep{model = hop.slip{}, alpha = 0.3, E = 35, basin_tolerance = 1e-17}"),
            "test:1: hop.sweep: basin_tolerance must be >= 1e-12, got 1e-17");
}

TEST_F(SweepBindingTest, CtrlCStopsTheSweepAndKeepsTheRowsDone) {
  clear_interrupt();
  std::thread sender([] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    std::raise(SIGINT);
  });
  auto start = std::chrono::steady_clock::now();
  std::string error = error_of(
      "hop.sweep{model = hop.slipic{}, alpha = hop.range(0.05, 0.3, 400), "
      "k = hop.range(2000, 8000, 10), E = 35, workers = 2}");
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  sender.join();
  EXPECT_NE(error.find("hop.sweep: interrupted after "), std::string::npos) << error;
  EXPECT_NE(error.find(" of 4000 cells; their rows are in hop.interrupted_study"),
            std::string::npos)
      << error;
  EXPECT_LT(seconds, 3.0);
  clear_interrupt();
  Results kept = results("return {rows = #hop.interrupted_study}");
  EXPECT_GT(kept.num("rows"), 0);
  EXPECT_LT(kept.num("rows"), 4000);
}

TEST_F(SweepBindingTest, PlotWritesAPngAndRejectsBadOptions) {
  std::filesystem::path folder =
      std::filesystem::temp_directory_path() / ("hoplab-plot-lua-" + std::to_string(getpid()));
  std::filesystem::create_directories(folder);
  const std::string png = (folder / "sweep.png").string();
  EXPECT_EQ(eval("local tr = hop.sweep{model = hop.slipic{}, alpha = hop.range(0.15, 0.25, 3), "
                 "k = hop.range(3000, 6000, 4), E = 35} "
                 "return hop.plot{trace = tr, x = 'k', y = {'basin_lower', 'basin_upper'}, "
                 "kind = 'band', group = 'alpha', where = 'stable', out = '" +
                 png + "', title = 'basins'}"),
            png);
  std::ifstream in(png, std::ios::binary);
  char header[4] = {};
  in.read(header, 4);
  EXPECT_EQ(std::string(header, 4), "\x89PNG");
  EXPECT_EQ(
      error_of("hop.plot{trace = hop.trace{columns = {'t', 'y'}}, y = 'y', out = 'a.jpg'}"),
      "test:1: hop.plot: out must be a file name ending in .png, .svg or .pdf, got \"a.jpg\"");
  EXPECT_EQ(error_of("hop.plot{trace = hop.trace{columns = {'t', 'y'}}, y = 'y', kind = 'pie', "
                     "out = 'a.png'}"),
            "test:1: hop.plot: kind must be one of \"lines\", \"points\", \"linespoints\", "
            "\"band\", \"image\", got \"pie\"");
  EXPECT_EQ(error_of("hop.plot{trace = hop.trace{columns = {'t', 'y'}}, y = 'vz', out = 'a.png'}"),
            "test:1: hop.plot: y must be a column of the trace (t, y), got \"vz\"");
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace hoplab::lua

namespace hoplab::lua {
namespace {

// The comparison options from Lua: named groups, every where= form (a knee = 0 selection among
// them), colours and dashes; each plot is drawn by gnuplot.
TEST_F(SweepBindingTest, PlotsCompareGroupsAndRowsTheScriptChooses) {
  const std::string out = std::filesystem::temp_directory_path() / "hoplab-plot-compare.png";
  const std::string chunk = R"(
    local tr = hop.trace{columns = {"knee", "alpha", "y"}}
    for knee = 0, 1 do for a = 1, 3 do tr:push{knee, a / 10, knee + a} end end
    local drawn = 0
    for _, where in ipairs{{knee = 0}, {{knee = 0}, {knee = 1, alpha = 0.2}},
                           function(row) return row.alpha > 0.15 end, "knee"} do
      hop.plot{trace = tr, x = "alpha", y = "y", group = "knee",
               label = {[0] = "forward", [1] = "backward"}, where = where,
               line_color = "navy", dash = "dashed", out = OUT}
      drawn = drawn + 1
    end
    return {drawn = drawn})";
  Results r = results("OUT = '" + out + "'" + chunk);
  EXPECT_EQ(r.num("drawn"), 4);
  EXPECT_TRUE(std::filesystem::exists(out));
  std::filesystem::remove(out);
  EXPECT_NE(error_of("hop.plot{trace = hop.trace{columns = {'t', 'y'}}, y = 'y', out = 'a.png', "
                     "where = {z = 1}}")
                .find("hop.plot: where must be keyed by columns of the trace, got \"z\""),
            std::string::npos);
  EXPECT_NE(error_of("local tr = hop.trace{columns = {'t', 'y'}} tr:push{0, 1} "
                     "hop.plot{trace = tr, y = 'y', out = 'a.png', line_color = 'plaid'}")
                .find("hop.plot: line_color must be \"#rrggbb\" or a colour name"),
            std::string::npos);
  EXPECT_NE(
      error_of("local tr = hop.trace{columns = {'t', 'y'}} tr:push{0, 1} "
               "hop.plot{trace = tr, y = 'y', out = 'a.png', where = function() return 1 end}")
          .find("hop.plot: where must be a function returning true or false, got 1 at row 1"),
      std::string::npos);
}

}  // namespace
}  // namespace hoplab::lua
