// Lua code that a call runs while C++ reads a trace or an options table (a where= predicate, a
// view's run=, a run's terrain function, an option table's metamethods) cannot change what C++
// holds: a push into a trace being read is an error naming the call that reads it, and option
// tables are read raw, so their metamethods never run. The lock tests were crashes (a write past
// the end of where='s row flags, a freed trace drawn), a hang or a misread before the lock; the
// raw-read tests (option tables, rows, data, sidecar parameters) guard what already held.
#include <unistd.h>

#include <filesystem>

#include "lua_fixture.hpp"

namespace hoplab::lua {
namespace {

namespace fs = std::filesystem;

class CallbackMutationTest : public LuaTest {
 protected:
  CallbackMutationTest() {
    out_ = fs::temp_directory_path() /
           ("hoplab-callbacks-" + std::to_string(getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(out_);
    runtime_.context().out_dir = out_;
    EXPECT_EQ(eval("tr = hop.trace{columns = {'t', 'y', 'vx'}, data = {t = {0, 1, 2, 3}, "
                   "y = {1, 2, 1, 2}, vx = {0, 1, 0, 1}}} calls = 0 return #tr"),
              "4");
  }
  ~CallbackMutationTest() override { fs::remove_all(out_); }

  // The error that `call` (a chunk raising through pcall) ends with, or "no error".
  std::string caught(const std::string& call) {
    return eval("local ok, err = pcall(function() " + call +
                " end) return ok and 'no error' or err");
  }

  fs::path out_;
};

const std::string kPushRefused =
    "trace:push: the trace (t, y, vx) is being read by hop.plot, which called back into Lua: a "
    "trace cannot change while a call reads it (change it after hop.plot returns)";

TEST_F(CallbackMutationTest, AWherePredicateCannotPushToTheTraceItFilters) {
  EXPECT_EQ(caught("hop.plot{trace = tr, y = 'y', out = 'a.svg', "
                   "where = function(r) tr:push{1, 1, 1} return true end}"),
            "test:1: " + kPushRefused);
  EXPECT_EQ(eval("return #tr"), "4");
  EXPECT_FALSE(fs::exists(out_ / "a.svg"));
  // Unlocked again once hop.plot returns, even after the error.
  EXPECT_EQ(eval("tr:push{1, 1, 1} return #tr"), "5");
}

TEST_F(CallbackMutationTest, AnImageWherePredicateCannotPushEither) {
  EXPECT_EQ(caught("hop.plot{trace = tr, x = 't', y = 'y', kind = 'image', color = 'vx', "
                   "out = 'i.svg', where = function(r) tr:push{1, 1, 1} return true end}"),
            "test:1: " + kPushRefused);
  EXPECT_EQ(eval("return #tr"), "4");
}

TEST_F(CallbackMutationTest, ALaterSeriesCannotPushToAnEarlierSeriesTrace) {
  EXPECT_EQ(caught("local other = hop.trace{columns = {'t', 'y'}, data = {t = {0, 1}, y = {1, 2}}} "
                   "hop.plot{out = 'b.svg', series = {{trace = tr, y = 'y'}, {trace = other, "
                   "y = 'y', where = function(r) tr:push{1, 1, 1} return true end}}}"),
            "test:1: " + kPushRefused);
  EXPECT_EQ(eval("return #tr"), "4");
}

TEST_F(CallbackMutationTest, APlotOptionTableRunsNoMetamethod) {
  // label, xrange and a y list are read raw: the (empty) tables as they are.
  EXPECT_EQ(eval("local meta = {__index = function(t, k) calls = calls + 1 tr:push{1, 1, 1} "
                 "return 'L' end, __len = function() calls = calls + 1 return 2 end} "
                 "hop.plot{trace = tr, y = 'y', out = 'c.svg', label = setmetatable({}, meta)} "
                 "return calls .. ' ' .. #tr"),
            "0 4");
  EXPECT_EQ(caught("hop.plot{trace = tr, y = 'y', out = 'd.svg', xrange = setmetatable({}, "
                   "{__index = function(t, i) calls = calls + 1 tr:push{1, 1, 1} return i end})}"),
            "test:1: hop.plot: xrange must be a list of 2 numbers, got a list of 0");
  EXPECT_EQ(caught("hop.plot{trace = tr, out = 'e.svg', y = setmetatable({}, {__index = "
                   "function(t, i) calls = calls + 1 tr:push{1, 1, 1} return 'y' end})}"),
            "test:1: hop.plot: y must be one or more column names, got none");
  EXPECT_EQ(eval("return calls .. ' ' .. #tr"), "0 4");
}

TEST_F(CallbackMutationTest, ACallbackOfACallbackCannotPushEither) {
  // A run inside where= whose alpha law pushes to the plotted trace: the law's error ends that
  // run (a command_error naming hop.plot), and the trace is unchanged.
  Results r = results(R"(
    local run
    hop.plot{trace = tr, y = 'y', out = 'g.svg', where = function(row)
      run = run or hop.slip{}:trajectory{y = 0.5, vx = 2.5, steps = 1,
                                          alpha = function() tr:push{1, 1, 1} return 0.42 end}
      return true
    end}
    return {ok = run.ok, failure = run.failure, reason = run.reason, rows = #tr})");
  EXPECT_EQ(r.str("ok"), "false");
  EXPECT_EQ(r.str("failure"), "command_error");
  EXPECT_NE(r.str("reason").find("is being read by hop.plot"), std::string::npos)
      << r.str("reason");
  EXPECT_EQ(r.num("rows"), 4);
  EXPECT_TRUE(fs::exists(out_ / "g.svg"));
}

TEST_F(CallbackMutationTest, TheTerrainOfAViewModelRunOrAPlannedRunCannotPushEither) {
  const std::string view = caught(R"(
    local grid = hop.trace{columns = {'alpha', 'E', 'y', 'vx'},
                           data = {alpha = {0.42, 0.44}, E = {35, 35}, y = {0.5, 0.5},
                                   vx = {2.5, 2.5}}}
    hop.view{trace = grid, x = 'alpha', y = 'E', color = 'y', out = 'v.html',
             model = hop.slip{}, steps = 1,
             terrain = function(x) grid:push(grid:row(1)) return 0 end})");
  EXPECT_NE(view.find("hop.view: terrain function failed at x = "), std::string::npos) << view;
  EXPECT_NE(view.find("trace:push: the trace (alpha, E, y, vx) is being read by hop.view"),
            std::string::npos)
      << view;
  const std::string planned = caught(R"(
    local planner = hop.deadbeat{model = hop.slipic{}}
    hop.plot{trace = tr, y = 'y', out = 'p.svg', where = function(row)
      return hop.slipic{}:trajectory{y = 0.5, vx = 2.5, steps = 1, planner = planner,
                                     terrain = function(x) tr:push{1, 1, 1} return 0 end}.ok
    end})");
  EXPECT_NE(planned.find("slipic:trajectory: terrain function failed at x = "), std::string::npos)
      << planned;
  EXPECT_NE(planned.find(kPushRefused), std::string::npos) << planned;
  EXPECT_EQ(eval("return #tr"), "4");
}

TEST_F(CallbackMutationTest, AViewRunCannotPushToTheGridItMaps) {
  EXPECT_EQ(caught("local sw = hop.trace{columns = {'alpha', 'k', 'y'}, data = {alpha = {0.3, "
                   "0.3, 0.4, 0.4}, k = {1, 2, 1, 2}, y = {1, 1, 1, 1}}} "
                   "hop.view{trace = sw, x = 'alpha', y = 'k', color = 'y', out = 'm.html', "
                   "run = function(row) sw:push{1, 1, 1} return nil end}"),
            "test:1: trace:push: the trace (alpha, k, y) is being read by hop.view, which called "
            "back into Lua: a trace cannot change while a call reads it (change it after "
            "hop.view returns)");
  EXPECT_FALSE(fs::exists(out_ / "m.html"));
}

TEST_F(CallbackMutationTest, AViewRunCannotPushToARunReturnedBefore) {
  const std::string error = caught(R"(
    local m = hop.slip{}
    local sw = hop.trace{columns = {'alpha', 'k', 'y'},
                         data = {alpha = {0.3, 0.4}, k = {1, 1}, y = {1, 1}}}
    local first
    hop.view{trace = sw, x = 'alpha', y = 'k', color = 'y', out = 'm.html',
             run = function(row)
               if first then first.trace:push(first.trace:row(1)) end
               first = m:trajectory{y = 0.5, vx = 2.5, alpha = hop.deg(24.3), steps = 1}
               return first
             end})");
  EXPECT_NE(error.find("trace:push: the trace (t, x, y, "), std::string::npos) << error;
  EXPECT_NE(error.find("is being read by hop.view"), std::string::npos) << error;
}

TEST_F(CallbackMutationTest, ARunsTerrainCannotPushToTheTraceAnimateDraws) {
  const std::string error = caught(R"(
    run = hop.slip{}:trajectory{y = 0.5, vx = 2.5, alpha = hop.deg(24.3), steps = 1,
      terrain = function(x)
        if run then run.trace:push(run.trace:row(1)) end
        return 0
      end}
    rows = #run.trace
    hop.animate{run = run, out = 'run.svg'})");
  EXPECT_NE(error.find("hop.animate: terrain function failed at x = "), std::string::npos) << error;
  EXPECT_NE(error.find("is being read by hop.animate, which called back into Lua"),
            std::string::npos)
      << error;
  EXPECT_EQ(eval("return rows == #run.trace"), "true");
  EXPECT_FALSE(fs::exists(out_ / "run.svg"));
}

TEST_F(CallbackMutationTest, ARunsTraceStaysAliveWhenACallbackDropsIt) {
  // The terrain function takes the trace out of the run table and collects garbage while
  // hop.animate draws it; hop.view's run= does the same to the run it returned before.
  EXPECT_EQ(eval(R"(
    local run
    run = hop.slip{}:trajectory{y = 0.5, vx = 2.5, alpha = hop.deg(24.3), steps = 1,
      terrain = function(x)
        if run then run.trace = nil collectgarbage() end
        return 0
      end}
    return hop.animate{run = run, out = 'dropped.svg'} ~= nil)"),
            "true");
  EXPECT_TRUE(fs::exists(out_ / "dropped.svg"));
  EXPECT_EQ(eval(R"(
    local m = hop.slip{}
    local sw = hop.trace{columns = {'alpha', 'k', 'y'},
                         data = {alpha = {0.3, 0.4}, k = {1, 1}, y = {1, 1}}}
    local last
    hop.view{trace = sw, x = 'alpha', y = 'k', color = 'y', out = 'v.html',
             run = function(row)
               if last then last.trace = nil collectgarbage() end
               last = m:trajectory{y = 0.5, vx = 2.5, alpha = hop.deg(24.3), steps = 1}
               return last
             end}
    return 'drawn')"),
            "drawn");
  EXPECT_TRUE(fs::exists(out_ / "v.html"));
}

TEST_F(CallbackMutationTest, AnAnimatedRunTableRunsNoMetamethod) {
  // The run's fields are read raw: an __index or a lying __len of its hops never runs.
  EXPECT_EQ(eval(R"(
    local res = hop.slip{}:trajectory{y = 0.5, vx = 2.5, alpha = hop.deg(24.3), steps = 1}
    local meta = {__index = function(t, k) calls = calls + 1 res.trace:push(res.trace:row(1))
                                           return {alpha = 0.3} end,
                  __len = function() calls = calls + 1 return 2^40 end}
    local rows = #res.trace
    hop.animate{run = {trace = res.trace, hops = setmetatable({}, meta)}, out = 'r.svg'}
    hop.animate{run = setmetatable({trace = res.trace}, meta), out = 's.svg'}
    return calls .. ' ' .. tostring(rows == #res.trace))"),
            "0 true");
}

TEST_F(CallbackMutationTest, APushedRowRunsNoMetamethod) {
  EXPECT_EQ(caught("tr:push(setmetatable({}, {__index = function(t, k) calls = calls + 1 "
                   "tr:push{1, 1, 1} return 1 end}))"),
            "test:1: trace:push: row is missing column \"t\" (columns: t, y, vx)");
  EXPECT_EQ(caught("tr:push(setmetatable({1, 2}, {__index = function(t, i) calls = calls + 1 "
                   "tr:push{1, 1, 1} return 1 end, __len = function() return 3 end}))"),
            "test:1: trace:push: row must be 3 values, got 2");
  EXPECT_EQ(eval("return calls .. ' ' .. #tr"), "0 4");
}

TEST_F(CallbackMutationTest, TraceDataWithALyingLengthIsReadAsItIs) {
  EXPECT_EQ(eval("local t = setmetatable({1, 2}, {__len = function() calls = calls + 1 "
                 "return 1e9 end, __index = function() calls = calls + 1 return 0 end}) "
                 "local made = hop.trace{columns = {'t'}, data = {t = t}} "
                 "return calls .. ' ' .. #made"),
            "0 2");
}

TEST_F(CallbackMutationTest, SidecarParametersRunNoPairsMetamethod) {
  EXPECT_EQ(eval("tr:csv('p.csv', {parameters = setmetatable({seed = 7}, {__pairs = "
                 "function(t) calls = calls + 1 tr:push{1, 1, 1} return next, t end})}) "
                 "return calls .. ' ' .. #tr"),
            "0 4");
  EXPECT_TRUE(fs::exists(out_ / "p.csv.json"));
}

TEST_F(CallbackMutationTest, AMapFunctionThatChangesTheJobsListGetsTheJobsAsGiven) {
  EXPECT_EQ(eval("local jobs = {10, 20, 30} "
                 "local out = hop.map{jobs = jobs, progress = false, fn = function(job, i) "
                 "jobs[i + 1] = -1 jobs[#jobs + 1] = 0 return {v = job} end} "
                 "local v = {} for _, x in ipairs(out:column('v')) do v[#v + 1] = "
                 "string.format('%g', x) end "
                 "return table.concat(v, ',')"),
            "10,20,30");
}

TEST_F(CallbackMutationTest, ACsvInsideAPlotCallbackIsRefusedToo) {
  EXPECT_EQ(caught("hop.plot{trace = tr, y = 'y', out = 'f.svg', "
                   "where = function(r) tr:csv('w.csv') return true end}"),
            "test:1: trace:csv: the trace (t, y, vx) is being read by hop.plot, which called back "
            "into Lua: a trace cannot change while a call reads it (change it after hop.plot "
            "returns)");
  EXPECT_FALSE(fs::exists(out_ / "w.csv"));
}

// Regression: a terrain function that steps the model it is the terrain of nests one error prefix
// per level until Lua's C stack overflows; the message was 14 kB of repeated prefixes.
TEST_F(CallbackMutationTest, ANestedCallbackErrorKeepsTheOuterCallAndTheInnermostCause) {
  const std::string error = caught(R"(
    local s = hop.slip{}
    local function h(x) return s:step{y = 1, vx = 5, alpha = 0.3, terrain = h}.ok and 0 or 0 end
    s:step{y = 1, vx = 5, alpha = 0.3, terrain = h})");
  EXPECT_LT(error.size(), 2000u) << error.size();
  EXPECT_NE(error.find("slip:step: terrain function failed at x = "), std::string::npos) << error;
  EXPECT_NE(error.find("characters of nested errors"), std::string::npos) << error;
  EXPECT_NE(error.find("stack overflow"), std::string::npos) << error;
}

}  // namespace
}  // namespace hoplab::lua
