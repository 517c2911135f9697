#pragma once
// The command line of hoplab, parsed without running anything (so tests and the fuzzer can call
// it). Two forms:
//
//   hoplab [-e CHUNK]... [-i] [--] [FILE.lua | -] [ARGS...]
//       Options come first, as lua.c has them. The first argument that is not an option is the
//       script ("-" reads it from standard input), and every argument after it goes to the
//       script, whatever it looks like. "--" ends the options: the next argument is the script
//       even if it starts with "-". An unknown option before the script is a usage error.
//   hoplab run FILE.lua --out DIR [--set NAME=VALUE]... [--sandbox] [-- ARGS...]
//       Batch mode ("run" must come first). Arguments for the script go after "--"; any other
//       unknown argument or option (--sett) is a usage error.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace hoplab::cli {

inline constexpr int kExitUsage = 2;

struct CommandLine {
  std::vector<std::string> chunks;  // -e CHUNK, in order
  bool interactive = false;         // -i
  bool dump_api = false;            // --dump-api: print the API reference and exit
  std::string script;               // FILE.lua, "-" for standard input, empty for none
  std::vector<std::string> script_args;
  bool batch = false;  // hoplab run
  std::string out_dir;
  std::map<std::string, std::string> params;  // --set NAME=VALUE
  bool sandbox = false;  // --sandbox (lua/sandbox.hpp), batch mode only
};

struct ParseResult {
  std::optional<CommandLine> command;  // empty: print `output` and `error`, exit with exit_code
  int exit_code = 0;
  std::string output;  // --help or --version text, for stdout
  std::string error;   // the usage error, for stderr (one line, "hoplab: ...")
};

// `args` are the arguments after the program name.
ParseResult parse_command_line(const std::vector<std::string>& args);

}  // namespace hoplab::cli
