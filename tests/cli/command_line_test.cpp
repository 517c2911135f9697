// The command-line parser alone: lua.c's option rules, "--", batch mode's strictness.
#include "hoplab/cli/command_line.hpp"

#include <gtest/gtest.h>

namespace hoplab::cli {
namespace {

using Args = std::vector<std::string>;

CommandLine parsed(const Args& args) {
  ParseResult result = parse_command_line(args);
  EXPECT_TRUE(result.command) << result.error;
  return result.command.value_or(CommandLine{});
}

std::string usage_error(const Args& args) {
  ParseResult result = parse_command_line(args);
  EXPECT_FALSE(result.command);
  EXPECT_EQ(result.exit_code, kExitUsage);
  return result.error;
}

TEST(CommandLine, ChunksThenTheScriptWithEverythingAfterItAsArguments) {
  // Before, -e took "s.lua" as a second chunk.
  CommandLine line = parsed({"-e", "x=1", "s.lua", "-e", "--", "--out"});
  EXPECT_EQ(line.chunks, Args{"x=1"});
  EXPECT_EQ(line.script, "s.lua");
  EXPECT_EQ(line.script_args, (Args{"-e", "--", "--out"}));
  EXPECT_FALSE(line.batch);
  EXPECT_EQ(parsed({"-e-- a comment", "-i"}).chunks, Args{"-- a comment"});
  EXPECT_TRUE(parsed({"-e-- a comment", "-i"}).interactive);
  EXPECT_EQ(parsed({"-e", "-1"}).chunks, Args{"-1"});
  EXPECT_EQ(parsed({"-", "a"}).script, "-");
}

// Issue 24: hoplab my.lua --out o4 ran the script, wrote its files into the current folder and
// exited 0; --out and --set after a script are batch-mode flags given to the wrong mode.
TEST(CommandLine, BatchFlagsInScriptModeAreUsageErrorsSuggestingRun) {
  for (const Args& args : {Args{"my.lua", "--out", "o4"}, Args{"my.lua", "a", "--set", "k=1"},
                           Args{"-i", "my.lua", "--out=o4"}, Args{"my.lua", "--set=k=1"}}) {
    const std::string error = usage_error(args);
    EXPECT_NE(error.find("batch-mode flag: hoplab run my.lua --out DIR"), std::string::npos)
        << error;
  }
  // After "--" they are the script's own arguments; other words starting so are too.
  EXPECT_EQ(parsed({"my.lua", "--", "--out", "o"}).script_args, (Args{"--", "--out", "o"}));
  EXPECT_EQ(parsed({"my.lua", "--outline"}).script_args, Args{"--outline"});
}

// --set alphas=16,18,20 is a list (Runtime::set_params splits it); an empty item is a mistake.
TEST(CommandLine, SetListsWithAnEmptyItemAreUsageErrors) {
  EXPECT_EQ(parsed({"run", "s.lua", "--out", "o", "--set", "a=16,18,20"}).params.at("a"),
            "16,18,20");
  for (const std::string value : {"16,,20", ",16", "16,"}) {
    const std::string error = usage_error({"run", "s.lua", "--out", "o", "--set", "a=" + value});
    EXPECT_NE(error.find("--set a: a list (comma-separated) must have no empty item, got '" +
                         value + "'"),
              std::string::npos)
        << error;
  }
}

TEST(CommandLine, DoubleDashEndsOptions) {
  CommandLine line = parsed({"-i", "--", "-odd.lua", "a"});
  EXPECT_EQ(line.script, "-odd.lua");
  EXPECT_EQ(line.script_args, Args{"a"});
  EXPECT_TRUE(parsed({"--"}).script.empty());
}

TEST(CommandLine, UnknownOptionsAreUsageErrors) {
  // Before, "--foo" became the script's name.
  EXPECT_NE(usage_error({"--foo", "s.lua"}).find("unknown option '--foo'"), std::string::npos);
  EXPECT_NE(usage_error({"-e"}).find("-e needs a chunk"), std::string::npos);
  EXPECT_NE(usage_error({"-x"}).find("unknown option '-x'"), std::string::npos);
}

TEST(CommandLine, BatchModeTakesScriptArgumentsAfterDoubleDashOnly) {
  CommandLine line =
      parsed({"run", "s.lua", "--out", "o", "--set", "k=5", "--set", "name=a=b", "--", "x", "--y"});
  EXPECT_TRUE(line.batch);
  EXPECT_EQ(line.script, "s.lua");
  EXPECT_EQ(line.out_dir, "o");
  EXPECT_EQ(line.params, (std::map<std::string, std::string>{{"k", "5"}, {"name", "a=b"}}));
  EXPECT_EQ(line.script_args, (Args{"x", "--y"}));
  // Before, a typo'd option (--sett) exited 0 with "k=5" passed on as arg[1].
  EXPECT_NE(usage_error({"run", "s.lua", "--out", "o", "--sett", "k=5"}).find("run:"),
            std::string::npos);
  EXPECT_NE(usage_error({"run", "s.lua", "--out", "o", "extra"}).find("run:"), std::string::npos);
  EXPECT_NE(usage_error({"run", "s.lua"}).find("--out"), std::string::npos);
  EXPECT_NE(usage_error({"run", "s.lua", "--out", "o", "--set", "k4000"})
                .find("--set expects name=value, got 'k4000'"),
            std::string::npos);
}

// Found by fuzz_cli: an empty script or --out was accepted; an empty script then meant "no
// script" (the REPL, or standard input) and an empty --out no batch folder at all.
TEST(CommandLine, EmptyScriptOrOutIsAUsageError) {
  EXPECT_NE(usage_error({"run", "", "--out", "o"}).find("script name is empty"), std::string::npos);
  EXPECT_NE(usage_error({"run", "s.lua", "--out", ""}).find("--out is empty"), std::string::npos);
  EXPECT_NE(usage_error({"", "a"}).find("script name is empty"), std::string::npos);
  EXPECT_NE(usage_error({"-i", "--", ""}).find("script name is empty"), std::string::npos);
}

TEST(CommandLine, HelpAndVersionExitZero) {
  for (const Args& args :
       {Args{"--help"}, Args{"-h"}, Args{"-v"}, Args{"--version"}, Args{"run", "--help"}}) {
    ParseResult result = parse_command_line(args);
    EXPECT_FALSE(result.command);
    EXPECT_EQ(result.exit_code, 0);
    EXPECT_FALSE(result.output.empty());
  }
}

}  // namespace
}  // namespace hoplab::cli
