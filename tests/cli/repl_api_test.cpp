// What a REPL user sees of the API contract: a run prints as a per-hop summary, counts print as
// integers and parameters as given, help() answers for methods by value and by name, and says
// so for names it does not know.
#include "cli_fixture.hpp"

namespace hoplab::test {
namespace {

using ReplApiTest = CliTest;

ProcessResult repl(const std::string& input) {
  ProcessOptions options;
  options.input = input;
  return run_hoplab({"-i"}, options);
}

TEST_F(ReplApiTest, ARunPrintsAsAPerHopSummary) {
  auto result =
      repl("hop.slip{}:trajectory{y = 0.5, vx = 2.5, alpha = hop.deg(24.33), steps = 2}\n");
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_TRUE(Contains(result.out, "hop.Run: ok, 2 hops"));
  EXPECT_TRUE(Contains(result.out, "alpha (deg)"));
  EXPECT_TRUE(Contains(result.out, "24.330"));
  EXPECT_FALSE(Contains(result.out, "touchdown = {"));  // not the nested tables
}

TEST_F(ReplApiTest, AFootJustBelowZeroPrintsAsZero) {
  // Ground at -1e-9 m: foot_y printed "-0.0000".
  auto result = repl(
      "hop.slip{}:trajectory{y = 0.5, vx = 2.5, alpha = hop.deg(24.3), steps = 1, "
      "terrain = -1e-9}\n");
  EXPECT_TRUE(Contains(result.out, "      0.0000  ")) << result.out;
  EXPECT_FALSE(Contains(result.out, "-0.0000"));
}

TEST_F(ReplApiTest, CountsPrintAsIntegersAndParametersAsGiven) {
  auto result = repl(
      "hop.legsim{}:run{y = 0.5, vx = 2.5, alpha = 0.32}.ode_steps\n"
      "hop.slip{}:stability_map{alpha_min = 0.4, alpha_max = 0.45, n_alpha = 2, k_min = 3000, "
      "k_max = 4000, n_k = 2, E = 35, y_min = 0.28, y_max = 0.6, n = 20}:row(1).n_fixed\n"
      "hop.legsim{}:model()\nhop.slipic{}\n");
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_FALSE(Contains(result.out, ".0\n"));
  EXPECT_TRUE(Contains(result.out, "m=5.4,"));
  EXPECT_FALSE(Contains(result.out, "5.3999999999999995"));
  EXPECT_TRUE(Contains(result.out, "hop.LegSimModel("));
}

TEST_F(ReplApiTest, HelpDescribesMethodsByValueAndByName) {
  auto result = repl("s = hop.slip{}\nhelp(s.step)\nhelp('s:step')\n");
  EXPECT_EQ(result.exit_code, 0) << result.err;
  // Both print the method's options with units and defaults, its fields and an example.
  const std::string head = "slip:step{x=0, y=, vx=, alpha=";
  const std::size_t first = result.out.find(head);
  ASSERT_NE(first, std::string::npos) << result.out;
  EXPECT_NE(result.out.find(head, first + 1), std::string::npos);
  EXPECT_TRUE(Contains(result.out, "number (rad), required"));
  EXPECT_TRUE(Contains(result.out, "stance_time, flight_time"));
  EXPECT_TRUE(Contains(result.out, "Example:"));
}

TEST_F(ReplApiTest, HelpSaysSoForUnknownNamesAndNil) {
  auto result = repl("help('hop.slipp')\nhelp(nil)\nhelp(42)\n");
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_TRUE(Contains(result.out, "help: no such name: hop.slipp"));
  EXPECT_TRUE(Contains(result.out, "help: nil has nothing to describe"));
  EXPECT_TRUE(Contains(result.out, "help: no help for 42"));
  EXPECT_FALSE(Contains(result.out, "spring-mass running experiments"));  // not the overview
}

// Issue 24: help(run) printed "trace a userdata"; help("hop.Run") and help("sim:run") said no
// such name; defaults printed as group="none", as if "none" were a value to pass.
TEST_F(ReplApiTest, HelpCoversRunAndStepResultsClassesAndMethodNames) {
  auto result = repl(
      "run = hop.slip{}:trajectory{y = 0.5, vx = 2.5, alpha = hop.deg(24.33), steps = 1}\n"
      "help(run)\nhelp(run.hops[1])\nhelp('hop.Run')\nhelp('sim:run')\nhelp('hop.Trace')\n"
      "help('hop.slipp')\nhelp(hop.plot)\n");
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_TRUE(Contains(result.out, "hop.Run: the result of a run")) << result.out;
  EXPECT_TRUE(Contains(result.out, "every row recorded (hop.Trace)"));
  EXPECT_TRUE(Contains(result.out, "hop.Step: the result of one step"));
  EXPECT_TRUE(Contains(result.out, "stance_time, flight_time"));
  EXPECT_TRUE(Contains(result.out, "legsim:run{"));  // the one class with a method run
  EXPECT_TRUE(Contains(result.out, "hop.Trace: "));
  EXPECT_TRUE(Contains(result.out, "no such name: hop.slipp; did you mean 'hop.slip'?"));
  EXPECT_TRUE(Contains(result.out, "group=,"));
  EXPECT_TRUE(Contains(result.out, "string, optional: column: one curve per distinct value"));
  EXPECT_FALSE(Contains(result.out, "\"none\""));
  EXPECT_FALSE(Contains(result.out, "a userdata"));
}

TEST_F(ReplApiTest, HelpOfAValueByNameShowsTheValue) {
  // It looked the value "0.1.0" up as a name: "help: no such name: 0.1.0".
  auto result = repl("help('hop.version')\n");
  EXPECT_TRUE(Contains(result.out, "hop.version = \"")) << result.out;
  EXPECT_FALSE(Contains(result.out, "no such name"));
}

TEST_F(ReplApiTest, HelpListsEverythingInHop) {
  auto result = repl("help()\n");
  for (const char* name : {"hop.slip", "hop.terrain", "hop.terrain.steps", "hop.version",
                           "hop.legsim", "hop.sweep", "hop.plot", "hop.range", "help"})
    EXPECT_TRUE(Contains(result.out, std::string("  ") + name + " ")) << name;
}

}  // namespace
}  // namespace hoplab::test
