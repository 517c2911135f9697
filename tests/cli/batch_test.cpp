// Batch mode: hoplab run FILE.lua --out DIR --set name=value.
#include <signal.h>
#include <sys/stat.h>

#include <cstring>
#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"

namespace hoplab::test {
namespace {

using BatchTest = CliTest;
namespace fs = std::filesystem;

const char* const kTraceScript = R"(
local tr = hop.trace{columns = {"t", "y", "E_total"}}
for i = 0, params.n - 1 do
  local t = i * params.dt
  tr:push{t = t, y = 1 - 0.5 * 9.81 * t * t, E_total = params.E}
end
tr:push{t = 1, y = 0/0, E_total = params.E}
print(tr:csv(params.name .. ".csv"))
)";

TEST_F(BatchTest, AScriptThatCannotBeReadMakesNoOutFolder) {
  // Issue 24: hoplab run nofile.lua --out o left an empty o/.
  auto out = dir_ / "o";
  auto result = run_hoplab({"run", (dir_ / "nofile.lua").string(), "--out", out.string()});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_TRUE(Contains(result.err, "run: cannot open " + (dir_ / "nofile.lua").string()))
      << result.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(BatchTest, AFailedRunRemovesTheOutFolderItMadeWhenNothingWasWrittenThere) {
  // Issue 24: a run that failed before writing anything left an empty o/ (and o/a/b).
  auto script = write("fails.lua", "error('no luck')");
  auto out = dir_ / "o" / "a" / "b";
  auto result = run_hoplab({"run", script, "--out", out.string()});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_TRUE(Contains(result.err, "no luck")) << result.err;
  EXPECT_FALSE(fs::exists(dir_ / "o"));
  // A folder that was there before stays, and so does one the run wrote a file into.
  fs::create_directories(dir_ / "kept");
  EXPECT_EQ(run_hoplab({"run", script, "--out", (dir_ / "kept").string()}).exit_code, 1);
  EXPECT_TRUE(fs::is_directory(dir_ / "kept"));
  auto half = write("half.lua", "hop.trace{columns = {'t'}}:csv('t.csv') error('after')");
  EXPECT_EQ(run_hoplab({"run", half, "--out", (dir_ / "w").string()}).exit_code, 1);
  EXPECT_TRUE(fs::exists(dir_ / "w" / "t.csv"));
}

TEST_F(BatchTest, SetListsArriveAsListsAndInTheSidecar) {
  auto script = write("list.lua", R"(
assert(#params.alphas == 3 and params.alphas[2] == 18 and params.k == 4500, "wrong params")
local tr = hop.trace{columns = {"t"}}
tr:push{t = params.alphas[1]}
tr:csv("a.csv")
)");
  auto out = dir_ / "out";
  auto result = run_hoplab(
      {"run", script, "--out", out.string(), "--set", "alphas=16,18,20", "--set", "k=4500"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  auto sidecar = nlohmann::json::parse(read(out / "a.csv.json"));
  EXPECT_EQ(sidecar["script_params"]["alphas"], nlohmann::json({16.0, 18.0, 20.0}));
  EXPECT_EQ(sidecar["script_params"]["k"], 4500.0);
}

// Issue 24: the sidecar recorded the planner as "hop.Deadbeat", its options lost.
TEST_F(BatchTest, ASidecarDescribesThePlannerWithAllItsOptions) {
  auto script = write("plan.lua", R"(
local s = hop.slip{}
local planner = hop.deadbeat{model = s, alpha_max = hop.deg(40), scan = 48}
local run = s:trajectory{y = 0.5, vx = 2.5, steps = 1, planner = planner,
                         commands = {{hop = 1, y = 0.5, vx = 2.5}}}
assert(run.ok, run.reason)
run.trace:csv("plan.csv")
)");
  auto out = dir_ / "out";
  auto result = run_hoplab({"run", script, "--out", out.string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  auto planner = nlohmann::json::parse(read(out / "plan.csv.json"))["call"]["inputs"]["planner"];
  EXPECT_EQ(planner["object"], "hop.Deadbeat") << planner.dump();
  EXPECT_EQ(planner["planner"]["scan"], 48);
  EXPECT_DOUBLE_EQ(planner["planner"]["alpha_max"].get<double>(), 40 * M_PI / 180);
  EXPECT_EQ(planner["planner"]["control"], "alpha");
  EXPECT_EQ(planner["model"]["model"], "slip");
  EXPECT_DOUBLE_EQ(planner["model"]["parameters"]["k"].get<double>(), 4000);
}

TEST_F(BatchTest, ScriptModeGivenOutIsAUsageErrorThatRunsNothing) {
  // Issue 24: hoplab my.lua --out o4 ran the script, wrote into the current folder, exited 0.
  auto script = write("my.lua", "print('ran')");
  auto result = run_hoplab({script, "--out", (dir_ / "o4").string()});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_TRUE(Contains(result.err, "--out is a batch-mode flag: hoplab run " + script))
      << result.err;
  EXPECT_EQ(result.out, "");
  EXPECT_FALSE(fs::exists(dir_ / "o4"));
}

TEST_F(BatchTest, WritesCsvUnderOutWithParams) {
  auto script = write("fall.lua", kTraceScript);
  auto out = dir_ / "out";
  auto result = run_hoplab({"run", script, "--out", out.string(), "--set", "n=4", "--set", "dt=0.1",
                            "--set", "E=35", "--set", "name=sub/fall"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.out, (out / "sub" / "fall.csv").string() + "\n");
  EXPECT_TRUE(Contains(result.err, "1 file written"));

  std::istringstream csv(read(out / "sub" / "fall.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "t,y,E_total");
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(std::getline(csv, line));
    double t, y, E;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf", &t, &y, &E), 3) << line;
    EXPECT_EQ(t, i * 0.1);  // full precision: bit-identical to the script's value
    EXPECT_EQ(y, 1 - 0.5 * 9.81 * t * t);
    EXPECT_EQ(E, 35.0);
  }
  std::getline(csv, line);
  EXPECT_EQ(line, "1,nan,35");
  EXPECT_FALSE(std::getline(csv, line));

  auto sidecar = nlohmann::json::parse(read(out / "sub" / "fall.csv.json"));
  EXPECT_EQ(sidecar["columns"][0]["unit"], "s");
  EXPECT_EQ(sidecar["columns"][2]["unit"], "J");
  EXPECT_EQ(sidecar["hoplab_version"], HOPLAB_VERSION);
  EXPECT_TRUE(Contains(sidecar["command"].get<std::string>(), "run " + script));
  EXPECT_TRUE(Contains(sidecar["command"].get<std::string>(), "--set name=sub/fall"));
  // No temporary files are left behind.
  int files = 0;
  for (auto& entry : fs::recursive_directory_iterator(out)) files += entry.is_regular_file();
  EXPECT_EQ(files, 2);
}

TEST_F(BatchTest, SetWithoutEqualsIsAUsageError) {
  auto script = write("x.lua", "print(1)");
  auto result = run_hoplab({"run", script, "--out", (dir_ / "o").string(), "--set", "k4000"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_TRUE(Contains(result.err, "--set expects name=value, got 'k4000'"));
  EXPECT_EQ(result.out, "");  // the script did not run
}

TEST_F(BatchTest, UnwritableOutIsAUsageError) {
  auto script = write("x.lua", "print(1)");
  auto file = write("plain-file", "");
  // A path through a regular file cannot be created, even by root.
  auto result = run_hoplab({"run", script, "--out", file + "/out"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_TRUE(Contains(result.err, "--out " + file + "/out cannot be written"));
  EXPECT_EQ(result.out, "");
}

TEST_F(BatchTest, ScriptErrorFailsTheRunAndWritesNoHalfFile) {
  auto script = write("half.lua", R"(
local tr = hop.trace{columns = {"t"}}
tr:push{t = 1}
tr:csv("good.csv")
tr:push{t = "oops"}
)");
  auto out = dir_ / "out";
  auto result = run_hoplab({"run", script, "--out", out.string()});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_TRUE(Contains(result.err, "half.lua:5: trace:push: t must be a number, got \"oops\""));
  EXPECT_EQ(read(out / "good.csv"), "t\n1\n");
}

TEST_F(BatchTest, CsvToAnUnwritablePathIsALuaError) {
  auto file = write("plain-file", "");
  auto script =
      write("w.lua", "local tr = hop.trace{columns = {'t'}} tr:csv('" + file + "/x.csv')");
  auto result = run_hoplab({"run", script, "--out", (dir_ / "o").string()});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_TRUE(Contains(result.err, "cannot write " + file + "/x.csv"));
}

TEST_F(BatchTest, SigintStopsTheRunWith130) {
  auto script = write("loop.lua", "print('started') io.stdout:flush() while true do end");
  ProcessOptions options;
  options.signal_on_output = "started";
  options.sigint_after = 0.2;
  auto result = run_hoplab({"run", script, "--out", (dir_ / "o").string()}, options);
  EXPECT_EQ(result.exit_code, 130);
}

// --out's rule: relative paths stay under OUT (.. out of it is an error), absolute paths are
// written where they say and the summary names them as outside. Before, ../ escaped OUT and the
// summary claimed every file was under it.
TEST_F(BatchTest, RelativePathsStayUnderOutAndTheSummarySaysWhereEachFileWent) {
  auto elsewhere = dir_ / "elsewhere.csv";
  auto script = write("paths.lua", R"(
local tr = hop.trace{columns = {"t"}, data = {t = {1}}}
tr:csv("a.csv")
tr:csv("sub/../b.csv")
tr:csv(params.absolute)
print(pcall(tr.csv, tr, "../escaped.csv"))
print(pcall(tr.csv, tr, "sub/../../escaped.csv"))
)");
  auto out = dir_ / "out";
  auto result =
      run_hoplab({"run", script, "--out", out.string(), "--set", "absolute=" + elsewhere.string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_TRUE(fs::exists(out / "a.csv"));
  EXPECT_TRUE(fs::exists(out / "b.csv"));
  EXPECT_TRUE(fs::exists(elsewhere));
  EXPECT_FALSE(fs::exists(dir_ / "escaped.csv"));
  EXPECT_TRUE(Contains(result.out, "false\ttrace:csv: path must be inside --out " + out.string() +
                                       " (no .. out of it), got \"../escaped.csv\""));
  EXPECT_TRUE(Contains(result.out, "got \"sub/../../escaped.csv\""));
  EXPECT_TRUE(Contains(result.err, "2 files written by hoplab under " + out.string() +
                                       " (a.csv, b.csv), 1 outside it (" + elsewhere.string() +
                                       ")"));
}

// A --set value reaches gnuplot as text only: the backquotes and system() below ran before.
TEST_F(BatchTest, SetValuesInPlotTextRunNoCommand) {
  auto script = write("plot.lua", R"(
local tr = hop.trace{columns = {"t", params.column}, data = {t = {0, 1}, [params.column] = {1, 2}}}
hop.plot{trace = tr, y = params.column, title = params.title, xlabel = params.title,
         label = params.title, out = params.out})");
  auto out = dir_ / "out";
  ProcessOptions options;
  options.working_directory = dir_.string();
  auto result =
      run_hoplab({"run", script, "--out", out.string(), "--set", "title=`touch pwn1`", "--set",
                  "column=y'.system('touch pwn2').'", "--set", "out=`touch pwn3`.svg"},
                 options);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  for (const char* marker : {"pwn1", "pwn2", "pwn3"}) {
    EXPECT_FALSE(fs::exists(dir_ / marker)) << marker;
    EXPECT_FALSE(fs::exists(out / marker)) << marker;
  }
  EXPECT_TRUE(fs::exists(out / "`touch pwn3`.svg"));
}

// A signal that ends the run while a large tr:csv is being written leaves neither the CSV nor
// its temporaries (.big.csv.tmp-XXXXXX); before, SIGTERM and SIGHUP left the temporaries.
TEST_F(BatchTest, SignalsDuringALargeCsvLeaveNoFiles) {
  auto script = write("big.lua", R"(
local t, y = {}, {}
for i = 1, 2000000 do t[i] = i * 1e-3; y[i] = math.sin(i) end
local tr = hop.trace{columns = {"t", "y"}, data = {t = t, y = y}}
print("writing") io.stdout:flush()
tr:csv("big.csv")
print("written")
)");
  for (int signal_number : {SIGTERM, SIGHUP, SIGINT}) {
    auto out = dir_ / ("out-" + std::to_string(signal_number));
    ProcessOptions options;
    options.signal_on_output = "writing";
    options.sigint_after = 0.15;
    options.signal_number = signal_number;
    auto result = run_hoplab({"run", script, "--out", out.string()}, options);
    EXPECT_EQ(result.exit_code, signal_number == SIGINT ? 130 : 128 + signal_number)
        << strsignal(signal_number) << "\n"
        << result.err;
    ASSERT_FALSE(Contains(result.out, "written")) << "the write finished before the signal";
    // Ctrl-C ends the run as a failure, which removes the --out folder it made and left empty;
    // a process killed by SIGTERM or SIGHUP leaves the folder, empty.
    if (signal_number == SIGINT) {
      EXPECT_FALSE(fs::exists(out));
      continue;
    }
    std::vector<std::string> left;
    for (auto& entry : fs::recursive_directory_iterator(out)) left.push_back(entry.path());
    EXPECT_TRUE(left.empty()) << strsignal(signal_number) << " left " << left.front();
  }
}

}  // namespace
}  // namespace hoplab::test
