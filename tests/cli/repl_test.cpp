// The REPL driven through a pipe with -i (plain prompts, no line editing).
#include <sys/stat.h>

#include "cli_fixture.hpp"

namespace hoplab::test {
namespace {

using ReplTest = CliTest;

// With `marker`, SIGINT goes `sigint_after` seconds after the marker appears on stdout (a fixed
// delay from the start fails on a loaded machine, where the process starts slowly).
ProcessResult session(const std::string& input, double sigint_after = -1,
                      const std::string& marker = "") {
  ProcessOptions options;
  options.input = input;
  options.sigint_after = sigint_after;
  options.signal_on_output = marker;
  return run_hoplab({"-i"}, options);
}

TEST_F(ReplTest, PrintsExpressions) {
  auto result = session("1+1\n");
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_EQ(result.out, "hop> 2\nhop> ");
}

TEST_F(ReplTest, MultiLineInputAndAnErrorInTheMiddle) {
  auto result = session(
      "function sq(x)\n"
      "  return x * x\n"
      "end\n"
      "hop.deg('ninety')\n"
      "sq(\n"
      "3)\n"
      "{a = 1, b = {2, 3}}\n");
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_EQ(result.out, "hop> .. .. hop> hop> .. 9\nhop> {a = 1, b = {2, 3}}\nhop> ");
  EXPECT_TRUE(Contains(result.err, "stdin:1: hop.deg: degrees must be a number, got \"ninety\""));
}

TEST_F(ReplTest, SyntaxErrorIsReportedAndTheSessionGoesOn) {
  auto result = session("x = = 1\nprint('still here')\n");
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_TRUE(Contains(result.err, "unexpected symbol near '='"));
  EXPECT_TRUE(Contains(result.out, "still here"));
}

TEST_F(ReplTest, HelpListsHopFunctions) {
  auto result = session("help()\nhelp(hop.trace{columns = {'t'}})\n");
  EXPECT_TRUE(Contains(result.out, "  hop.deg  "));
  EXPECT_TRUE(Contains(result.out, "  hop.terrain.steps  "));
  EXPECT_TRUE(Contains(result.out, "  hop.version  "));
  EXPECT_TRUE(Contains(result.out, "  trace:csv  "));
}

TEST_F(ReplTest, CtrlCStopsARunAndTheSessionGoesOn) {
  // The loop is interrupted; the line after it still runs.
  auto result = session("print('looping') io.stdout:flush() while true do end\nprint('after')\n",
                        0.2, "looping");
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_TRUE(Contains(result.err, "interrupted"));
  EXPECT_TRUE(Contains(result.out, "after\n"));
}

TEST_F(ReplTest, CtrlCStopsALongCppComputation) {
  // A fixed-point scan over a million apex heights runs in C++ and polls the Ctrl-C flag.
  auto result = session(
      "s = hop.slip{}\nprint('scanning') io.stdout:flush() s:fixed_points{alpha = 0.45, E = 35, "
      "n = 1000000}\nprint('after')\n",
      0.3, "scanning");
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_TRUE(Contains(result.err, "interrupted"));
  EXPECT_TRUE(Contains(result.err, "in method 'fixed_points'"));
  EXPECT_TRUE(Contains(result.out, "after\n"));
}

TEST_F(ReplTest, RunsAfterAChunkWithDashI) {
  ProcessOptions options;
  options.input = "x * 2\n";
  auto result = run_hoplab({"-e", "x = 21", "-i"}, options);
  EXPECT_EQ(result.out, "hop> 42\nhop> ");
}

TEST_F(ReplTest, AHistoryThatIsNotARegularFileIsIgnoredWithAWarning) {
  // Issue 27: with ~/.hoplab_history a FIFO the REPL on a terminal blocked forever reading it
  // (and with /dev/zero grew to GBs). `script` gives hoplab a terminal.
  ASSERT_EQ(mkfifo((dir_ / ".hoplab_history").c_str(), 0600), 0);
  ProcessOptions options;
  options.program = "/usr/bin/script";
  options.env = {"HOME=" + dir_.string(), "TERM=dumb"};
  options.input = "print(6 * 7)\n";
  options.hold_stdin = 2;  // then EOF: script passes it on as Ctrl-D
  auto result = run_hoplab({"-qec", HOPLAB_EXE, "/dev/null"}, options);
  EXPECT_EQ(result.exit_code, 0) << result.out << result.err;
  EXPECT_TRUE(Contains(result.out, "is not a regular file; history is not kept"));
  EXPECT_TRUE(Contains(result.out, "42"));
}

TEST_F(ReplTest, AChunkNestedTooDeeplyNamesItsChunk) {
  // Issue 27: 300 parentheses printed a bare "C stack overflow".
  auto result = session("return " + std::string(300, '(') + "1" + std::string(300, ')') +
                        "\nprint('after')\n");
  EXPECT_TRUE(Contains(result.err,
                       "stdin: the chunk nests too deeply to compile (C stack "
                       "overflow)"));
  EXPECT_TRUE(Contains(result.out, "after"));
}

}  // namespace
}  // namespace hoplab::test
