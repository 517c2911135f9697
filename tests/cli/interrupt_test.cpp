// Ctrl-C as a user meets it, through the built executable: inside coroutines, after a pcall that
// caught it, at the REPL prompt of hoplab -i, while printing a value, and in a sweep over a Lua
// terrain (which keeps the cells it finished).
#include "cli_fixture.hpp"

namespace hoplab::test {
namespace {

using InterruptTest = CliTest;

// SIGINT `after` seconds after `marker` appears on stdout (from the start when it is empty), so
// a slow start (the ASan build on a loaded machine) never gets the signal before the script runs.
ProcessResult interrupted(const std::vector<std::string>& args, const std::string& input,
                          double after, const std::string& marker = "") {
  ProcessOptions options;
  options.input = input;
  options.signal_on_output = marker;
  options.sigint_after = after;
  return run_hoplab(args, options);
}

TEST_F(InterruptTest, CtrlCStopsLuaCodeInsideACoroutine) {
  auto script = write("co.lua",
                      "print('started') io.stdout:flush()\n"
                      "coroutine.wrap(function() while true do end end)()\n");
  auto result = interrupted({script}, "", 0.3, "started");
  EXPECT_EQ(result.exit_code, 130);
  EXPECT_TRUE(Contains(result.err, "interrupted"));
}

TEST_F(InterruptTest, ARealErrorAfterACaughtCtrlCExitsOne) {
  auto script = write("caught.lua",
                      "print('started') io.stdout:flush()\n"
                      "local ok = pcall(function() while true do end end)\n"
                      "print('caught', ok) io.stdout:flush()\n"
                      "error('a real error')\n");
  auto result = interrupted({script}, "", 0.3, "started");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_TRUE(Contains(result.out, "caught\tfalse"));
  EXPECT_TRUE(Contains(result.err, "a real error"));
}

TEST_F(InterruptTest, AfterACaughtCtrlCTheScriptWritesItsFilesAndExitsZero) {
  auto script = write("keep.lua",
                      "print('started') io.stdout:flush()\n"
                      "pcall(function() while true do end end)\n"
                      "local tr = hop.trace{columns = {'t'}} tr:push{1}\n"
                      "tr:csv('kept.csv')\n");
  auto result = interrupted({"run", script, "--out", (dir_ / "out").string()}, "", 0.3, "started");
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_TRUE(std::filesystem::exists(dir_ / "out" / "kept.csv"));
}

TEST_F(InterruptTest, DashISurvivesCtrlCAtThePrompt) {
  // Nothing runs when the signal comes: the REPL waits at its prompt for the next line.
  ProcessOptions options;
  options.input = "";
  options.sigint_after = 1.0;
  options.hold_stdin = 2.5;
  options.input_after_hold = "print('alive')\n";
  auto result = run_hoplab({"-i"}, options);
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_TRUE(Contains(result.out, "alive"));
}

TEST_F(InterruptTest, AToStringThatLoopsStopsAndTheSessionGoesOn) {
  auto result = interrupted(
      {"-i"},
      "x = setmetatable({}, {__tostring = function() while true do end end})\nx\nprint('next')\n",
      1.5);
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_TRUE(Contains(result.err, "interrupted"));
  EXPECT_TRUE(Contains(result.out, "next"));
}

TEST_F(InterruptTest, ASweepOverALuaTerrainKeepsTheCellsItFinished) {
  // The signal comes 0.5 s after the sweep starts (under ASan on a loaded machine the start
  // alone took that long, and no cell was done).
  auto script = write("sweep.lua",
                      "print('sweeping') io.stdout:flush()\n"
                      "local ok, e = pcall(hop.sweep, {model = hop.slip{}, workers = 1,\n"
                      "  alpha = hop.range(0.3, 0.5, 4000), E = 35, y = hop.range(0.28, 0.6, 12),\n"
                      "  terrain = function(x) return 0 end})\n"
                      "print(tostring(e))\n"
                      "print('kept', #hop.interrupted_study)\n");
  ProcessOptions options;
  options.signal_on_output = "sweeping";
  options.sigint_after = 0.5;
  auto result = run_hoplab({script}, options);
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_TRUE(Contains(result.out, "hop.sweep: interrupted after "));
  EXPECT_TRUE(Contains(result.out, "kept\t"));
  EXPECT_FALSE(Contains(result.out, "kept\t0\n"));
}

TEST_F(InterruptTest, AnIgnoredSigintStaysIgnored) {
  // Issue 27: `trap '' INT` (or nohup's parent) was overridden by the script's Ctrl-C handler.
  ProcessOptions options;
  options.program = "/bin/sh";
  options.signal_on_output = "started";
  options.sigint_after = 0.2;
  auto result = run_hoplab({"-c", std::string("trap '' INT; exec ") + HOPLAB_EXE +
                                      " -e \"print('started') io.stdout:flush() "
                                      "local t = os.clock() while os.clock() - t < 1 do end "
                                      "print('finished')\""},
                           options);
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_TRUE(Contains(result.out, "finished"));
}

TEST_F(InterruptTest, CtrlCDuringTheRunsOfAViewStopsItWith130) {
  // Issue 27: Ctrl-C while hop.view ran the ODE leg for its cells exited 1 with "run.trace must
  // be a trace with at least one row".
  auto script = write("view.lua",
                      "local n = 40 local a, k, y, vx = {}, {}, {}, {}\n"
                      "for i = 1, n do a[i] = hop.deg(17 + i / 20) k[i] = 4000 + i y[i] = 0.5 "
                      "vx[i] = 2.5 end\n"
                      "local grid = hop.trace{columns = {'alpha', 'k', 'y', 'vx'}, data = {alpha = "
                      "a, k = k, y = y, vx = vx}}\n"
                      "print('started') io.stdout:flush()\n"
                      "hop.view{trace = grid, x = 'alpha', y = 'k', color = 'y', out = 'v.html', "
                      "model = hop.legsim{}:model(), steps = 20}\n");
  auto result = interrupted({"run", script, "--out", (dir_ / "out").string()}, "", 0.5, "started");
  EXPECT_EQ(result.exit_code, 130) << result.err;
  EXPECT_TRUE(Contains(result.err, "interrupted"));
  EXPECT_FALSE(Contains(result.err, "at least one row"));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "out" / "v.html"));
}

}  // namespace
}  // namespace hoplab::test
