// Script modes of the executable: files with arguments, -e chunks, stdin, errors, exit codes.
#include "cli_fixture.hpp"

namespace hoplab::test {
namespace {

TEST_F(CliTest, VersionAndHelp) {
  auto version = run_hoplab({"--version"});
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_EQ(version.out, "hoplab " HOPLAB_VERSION "\n");
  auto help = run_hoplab({"--help"});
  EXPECT_EQ(help.exit_code, 0);
  for (const char* mode :
       {"hoplab FILE.lua", "hoplab -e", "hoplab -i", "hoplab run FILE.lua", "e.g. hoplab run"})
    EXPECT_TRUE(Contains(help.out, mode));
}

TEST_F(CliTest, ScriptGetsArgLikeLua) {
  auto script = write("args.lua", "print(#arg, arg[0] == ..., select('#', ...), arg[1], arg[2])");
  auto result = run_hoplab({script, "a", "-x"});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.out, "2\tfalse\t2\ta\t-x\n");
}

TEST_F(CliTest, ChunksRunInOrder) {
  auto result = run_hoplab({"-e", "x = 20", "-e", "print(x + 1, hop.todeg(math.pi))"});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.out, "21\t180.0\n");
}

TEST_F(CliTest, DashReadsTheScriptFromStdin) {
  ProcessOptions options;
  options.input = "print('from stdin', ...)\n";
  auto result = run_hoplab({"-", "one"}, options);
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.out, "from stdin\tone\n");
}

TEST_F(CliTest, MissingScriptExits2WithAClearMessage) {
  auto result = run_hoplab({(dir_ / "nope.lua").string()});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_TRUE(Contains(result.err, "hoplab: cannot open " + (dir_ / "nope.lua").string()));
  EXPECT_EQ(run_hoplab({"run", (dir_ / "nope.lua").string(), "--out", dir_.string()}).exit_code, 2);
}

TEST_F(CliTest, SyntaxErrorNamesFileAndLine) {
  auto script = write("bad.lua", "local a = 1\nlocal b = = 2\n");
  auto result = run_hoplab({script});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_TRUE(Contains(result.err, "hoplab: " + script + ":2: unexpected symbol near '='"));
}

TEST_F(CliTest, RuntimeErrorPrintsLocationAndTraceback) {
  auto script = write("err.lua", "local function f()\n  hop.deg('x')\nend\nf()\n");
  auto result = run_hoplab({script});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_TRUE(Contains(result.err,
                       "hoplab: " + script + ":2: hop.deg: degrees must be a number, got \"x\""));
  EXPECT_TRUE(Contains(result.err, "stack traceback:"));
  EXPECT_TRUE(Contains(result.err, "in local 'f'"));
  EXPECT_EQ(run_hoplab({"-e", "error('x')"}).exit_code, 1);
}

TEST_F(CliTest, SigintStopsAScriptWithStatus130) {
  auto script = write("loop.lua", "print('started') io.stdout:flush()\nwhile true do end\n");
  ProcessOptions options;
  options.signal_on_output = "started";  // not a fixed delay: a loaded machine starts slowly
  options.sigint_after = 0.2;
  auto result = run_hoplab({script}, options);
  EXPECT_EQ(result.exit_code, 130);
  EXPECT_EQ(result.out, "started\n");
  EXPECT_TRUE(Contains(result.err, "interrupted"));
}

TEST_F(CliTest, UnknownOptionIsAUsageError) {
  auto result = run_hoplab({"--frobnicate"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_FALSE(result.err.empty());
}

// Through the executable: the script after -e runs as a script (before, as a second chunk),
// and arguments after "--" in batch mode reach it.
TEST_F(CliTest, ChunkThenScript) {
  auto script = write("s.lua", "print('script', x, ...)");
  auto result = run_hoplab({"-e", "x = 1", script, "--not-an-option"});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.out, "script\t1\t--not-an-option\n");
}

TEST_F(CliTest, BatchTypoIsAUsageErrorAndDoubleDashPassesArguments) {
  auto script = write("s.lua", "print('ran', ...)");
  auto typo = run_hoplab({"run", script, "--out", (dir_ / "o").string(), "--sett", "k=5"});
  EXPECT_EQ(typo.exit_code, 2);
  EXPECT_EQ(typo.out, "");  // the script did not run
  EXPECT_TRUE(Contains(typo.err, "--sett"));
  auto passed = run_hoplab({"run", script, "--out", (dir_ / "o").string(), "--", "--sett", "k=5"});
  EXPECT_EQ(passed.exit_code, 0) << passed.err;
  EXPECT_EQ(passed.out, "ran\t--sett\tk=5\n");
}

}  // namespace
}  // namespace hoplab::test
