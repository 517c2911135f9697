// hop.map and hop.mpi from Lua, and what every study call shares (study_call.hpp): rows in job
// order, failing jobs under on_error, checkpoints that resume and refuse another study, Ctrl-C
// that keeps finished cells in m:stability_map and hop.map, and errors naming the parameter.
#include <stdlib.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <thread>

#include "hoplab/core/interrupt.hpp"
#include "hoplab/engine/mpi.hpp"
#include "lua_fixture.hpp"

namespace hoplab::lua {
namespace {

class MapBindingTest : public LuaTest {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/hoplab-map-XXXXXX";
    dir_ = mkdtemp(pattern);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  std::filesystem::path dir_;
};

// The rows against the values each job's fn computed, written out by hand here.
TEST_F(MapBindingTest, RowsComeInJobOrderWithTheJobNumberAndSortedNames) {
  Results r = results(R"(
    local tr, failed = hop.map{jobs = {0.5, 0.25, 2}, fn = function(x, i)
      if i == 2 then return nil end                          -- no row
      if i == 3 then return {{y = x, ok = true}, {y = -x, ok = false}} end
      return {y = x * x, ok = x > 1}
    end}
    local job, y, ok = tr:column("job"), tr:column("y"), tr:column("ok")
    return {rows = #tr, columns = table.concat(tr:columns(), ","), failed = #failed,
            job1 = job[1], job2 = job[2], job3 = job[3], y1 = y[1], y2 = y[2], y3 = y[3],
            ok1 = ok[1], ok2 = ok[2]})");
  EXPECT_EQ(r.num("rows"), 3);
  EXPECT_EQ(r.str("columns"), "job,ok,y");
  EXPECT_EQ(r.num("failed"), 0);
  EXPECT_EQ(r.num("job1"), 1);
  EXPECT_EQ(r.num("job2"), 3);
  EXPECT_EQ(r.num("job3"), 3);
  EXPECT_EQ(r.num("y1"), 0.25);
  EXPECT_EQ(r.num("y2"), 2);
  EXPECT_EQ(r.num("y3"), -2);
  EXPECT_EQ(r.num("ok1"), 0);
  EXPECT_EQ(r.num("ok2"), 1);
}

TEST_F(MapBindingTest, FixedColumnsKeepTheirOrderAndMissingValuesAreNaN) {
  Results r = results(R"(
    local tr = hop.map{n = 2, columns = {"b", "a"}, fn = function(i)
      if i == 1 then return {a = 1} end
      return {a = 2, b = 3}
    end}
    local b = tr:column("b")
    return {columns = table.concat(tr:columns(), ","), b1_nan = b[1] ~= b[1], b2 = b[2]})");
  EXPECT_EQ(r.str("columns"), "job,b,a");
  EXPECT_TRUE(r.flag("b1_nan"));
  EXPECT_EQ(r.num("b2"), 3);
}

TEST_F(MapBindingTest, AJobThatRaisesIsRecordedOrStopsTheStudyAsChosen) {
  Results recorded = results(R"(
    local tr, failed = hop.map{n = 4, on_error = "record", fn = function(i)
      if i == 2 then error("no foothold", 0) end
      return {x = i}
    end}
    local x = tr:column("x")
    return {rows = #tr, failed = #failed, cell = failed[1].cell, job = failed[1].job,
            message = failed[1].message, nan = x[2] ~= x[2], x4 = x[4]})");
  EXPECT_EQ(recorded.num("rows"), 4);
  EXPECT_EQ(recorded.num("failed"), 1);
  EXPECT_EQ(recorded.num("cell"), 2);
  EXPECT_EQ(recorded.num("job"), 2);
  EXPECT_EQ(recorded.str("message"), "no foothold");
  EXPECT_TRUE(recorded.flag("nan"));
  EXPECT_EQ(recorded.num("x4"), 4);

  EXPECT_EQ(error_of("hop.map{n = 4, fn = function(i) if i == 3 then error('no foothold', 0) end "
                     "return {x = i} end}"),
            "test:1: hop.map: cell 3 (job = 3) failed: no foothold (the rows of the 2 of 4 "
            "cells that finished are in hop.interrupted_study; on_error = \"record\" records a "
            "failed cell and goes on)");
  Results kept = results("return {rows = #hop.interrupted_study}");
  EXPECT_EQ(kept.num("rows"), 3);  // jobs 1 and 2, and the failed job's row of NaN
  EXPECT_EQ(error_of("hop.map{n = 2, fn = function() return 'x' end}")
                .find("test:1: hop.map: cell 1 (job = 1) failed: fn's result must be a row {name = "
                      "number, ...}, a list of rows, or nil, got \"x\""),
            0u);
}

TEST_F(MapBindingTest, ACheckpointResumesTheSameStudyAndRefusesAnother) {
  const std::string journal = path("jobs.ckpt");
  const std::string call = "hop.map{n = 6, checkpoint = '" + journal +
                           "', fn = function(i) calls = calls + 1 return {y = i * scale} end}";
  Results first = results("calls = 0 scale = 2 local tr = " + call + " return {calls = calls}");
  EXPECT_EQ(first.num("calls"), 6);
  Results again =
      results("calls = 0 local tr = " + call + " return {calls = calls, y6 = tr:column('y')[6]}");
  EXPECT_EQ(again.num("calls"), 0);
  EXPECT_EQ(again.num("y6"), 12);
  // Another function (another upvalue) is another study.
  const std::string other = "local k = 3 hop.map{n = 6, checkpoint = '" + journal +
                            "', fn = function(i) return {y = i * k} end}";
  EXPECT_NE(error_of(other).find("hop.map: checkpoint must be a checkpoint of this study (or a "
                                 "new file), got \"" +
                                 journal + "\" (written for another study, /study/fn"),
            std::string::npos)
      << error_of(other);
  EXPECT_EQ(error_of("hop.map{n = 1, fn = print, checkpoint = '" + path("none/x.ckpt") + "'}"),
            "test:1: hop.map: checkpoint must be a file in an existing folder this process can "
            "write, got \"" +
                path("none/x.ckpt") + "\" (No such file or directory)");
}

TEST_F(MapBindingTest, CtrlCKeepsTheFinishedCellsOfEveryStudy) {
  const std::vector<std::pair<std::string, std::string>> studies = {
      {"hop.map",
       "hop.map{n = 5000, fn = function(i) local s = 0 for j = 1, 1e5 do s = s + j "
       "end return {s = s} end}"},
      {"slip:stability_map",
       "hop.slip{}:stability_map{alpha_min = 0.3, alpha_max = 0.5, n_alpha = 300, k_min = 3000, "
       "k_max = 6000, n_k = 20, E = 35, y_min = 0.3, y_max = 0.6, n = 40, workers = 2}"},
  };
  for (const auto& [name, chunk] : studies) {
    SCOPED_TRACE(name);
    clear_interrupt();
    std::thread sender([] {
      std::this_thread::sleep_for(std::chrono::milliseconds(300));
      std::raise(SIGINT);
    });
    const std::string error = error_of(chunk);
    sender.join();
    clear_interrupt();
    EXPECT_EQ(error.find("test:1: " + name + ": interrupted after "), 0u) << error;
    Results kept = results("return {rows = #hop.interrupted_study}");
    EXPECT_GT(kept.num("rows"), 0) << error;
    results("hop.interrupted_study = nil return {}");
  }
}

// Each cell of a periodic scan holds what m:periodic_alpha or m:periodic_k finds alone.
TEST_F(MapBindingTest, PeriodicScanCellsAreThePeriodicCallsOfEachApex) {
  Results r = results(R"(
    local m = hop.slip{}
    local tr = hop.periodic_scan{model = m, y = {0.5, 0.55}, vx = hop.range(2, 3, 3), workers = 2}
    local worst, rows, cells = 0, #tr, 0
    for _, y in ipairs{0.5, 0.55} do
      for _, vx in ipairs(hop.range(2, 3, 3)) do
        local p = m:periodic_alpha{y = y, vx = vx}
        for i = 1, #tr do
          if tr:column("y")[i] == y and tr:column("vx")[i] == vx then
            cells = cells + 1
            worst = math.max(worst, math.abs(tr:column("alpha")[i] - p.alpha))
          end
        end
      end
    end
    local tk = hop.periodic_scan{model = m, solve = "k", y = 0.5, vx = 2.5,
                                 alpha = {hop.deg(22), hop.deg(24)}}
    local k24 = m:periodic_k{y = 0.5, vx = 2.5, alpha = hop.deg(24)}.k
    return {rows = rows, cells = cells, worst = worst, k_columns = table.concat(tk:columns(), ","),
            k24 = tk:column("k")[2] - k24})");
  EXPECT_EQ(r.num("rows"), 6);
  EXPECT_EQ(r.num("cells"), 6);
  EXPECT_EQ(r.num("worst"), 0);
  EXPECT_EQ(r.str("k_columns"), "y,vx,alpha,k,slope,stable,n_solutions");
  EXPECT_EQ(r.num("k24"), 0);
  EXPECT_EQ(error_of("hop.periodic_scan{model = hop.slip{}, y = 0.5, vx = 2, k_min = 3}"),
            "test:1: hop.periodic_scan: k_min must be left out with solve = \"alpha\", got given");
  EXPECT_EQ(error_of("hop.periodic_scan{model = hop.slip{}, solve = 'k', y = 0.5, vx = 2}"),
            "test:1: hop.periodic_scan: alpha must be given (a number or a list of numbers), "
            "got nil");
}

TEST_F(MapBindingTest, BadInputNamesTheParameter) {
  EXPECT_EQ(error_of("hop.map{n = 2, jobs = {1}, fn = print}"),
            "test:1: hop.map: jobs must be given without n (jobs or n, not both), got both");
  EXPECT_EQ(error_of("hop.map{fn = print}"),
            "test:1: hop.map: jobs or n must be given, got neither");
  EXPECT_EQ(error_of("hop.map{jobs = {}, fn = print}"),
            "test:1: hop.map: jobs must be a non-empty list, got an empty one");
  EXPECT_EQ(error_of("hop.map{n = 0, fn = print}"),
            "test:1: hop.map: n must be a whole number in [1, 1e7], got 0");
  EXPECT_EQ(error_of("hop.map{n = 2, fn = 3}"),
            "test:1: hop.map: fn must be a function(job, i), got 3");
  EXPECT_EQ(error_of("hop.map{n = 2, fn = print, columns = {'a', 'a'}}"),
            "test:1: hop.map: columns[2] must be a name not given before, got \"a\" twice");
  EXPECT_EQ(error_of("hop.map{n = 2, fn = print, workers = 2}")
                .find("test:1: hop.map: unknown option workers"),
            0u);
  EXPECT_EQ(error_of("hop.map{n = 2, fn = print, on_error = 'skip'}")
                .find("test:1: hop.map: on_error must be "),
            0u);
  EXPECT_EQ(error_of("hop.sweep{model = hop.slip{}, alpha = 0.3, E = 35, checkpoint = ''}"),
            "test:1: hop.sweep: checkpoint must be a file name, got \"\"");
}

TEST_F(MapBindingTest, MpiSaysRankZeroOfOneOutsideMpirun) {
  Results r = results("return {rank = hop.mpi.rank, size = hop.mpi.size, built = hop.mpi.built}");
  EXPECT_EQ(r.num("rank"), 0);
  EXPECT_EQ(r.num("size"), 1);
  EXPECT_EQ(r.flag("built"), mpi::built_with_mpi());
}

}  // namespace
}  // namespace hoplab::lua
