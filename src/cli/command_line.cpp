#include "hoplab/cli/command_line.hpp"

#include <CLI/CLI.hpp>
#include <sstream>

#include "hoplab/core/version.hpp"

namespace hoplab::cli {
namespace {

const char* const kUsage =
    "Usage:\n"
    "  hoplab                         interactive REPL (prompt hop> ; help() inside)\n"
    "  hoplab FILE.lua [ARGS...]      run a script; arg[1..] = ARGS\n"
    "      e.g. hoplab examples/quickstart.lua\n"
    "  hoplab -e 'CHUNK'              run a chunk (-e may be repeated)\n"
    "      e.g. hoplab -e 'print(hop.deg(17.8))'\n"
    "  hoplab -                       run a script read from standard input\n"
    "  hoplab -i                      REPL even on a pipe: printf '1+1\\n' | hoplab -i\n"
    "  hoplab run FILE.lua --out DIR --set name=value ... [--sandbox] [-- ARGS...]\n"
    "                                 batch mode for CI: CSV under DIR, params.name = value\n"
    "                                 (a number, a string, or a list: --set alphas=16,18,20);\n"
    "                                 --sandbox: no os.execute, io.open, debug, ... (untrusted)\n"
    "      e.g. hoplab run examples/quickstart.lua --out out/quickstart --set steps=5\n"
    "Options (before the script; every argument after the script goes to it):\n"
    "  -e CHUNK      run CHUNK before the script\n"
    "  -i            enter the REPL after any script or chunk\n"
    "  -v, --version print the version\n"
    "  --dump-api    print the Lua API reference (Markdown, docs/API.md)\n"
    "  -h, --help    print this help\n"
    "  --            end of options: the next argument is the script\n"
    "Exit status: 0 success, 1 Lua error, 2 usage error or missing script, 130 Ctrl-C,\n"
    "128+N killed by signal N.\n";

ParseResult usage_error(const std::string& message) {
  ParseResult result;
  result.exit_code = kExitUsage;
  result.error = "hoplab: " + message + " (hoplab --help for usage)";
  return result;
}

ParseResult exit_with(const std::string& output) {
  ParseResult result;
  result.output = output;
  return result;
}

std::string version_text() {
  return std::string("hoplab ") + kVersion + "\n";
}

// --set NAME=VALUE into params; a usage error for a missing name or "=", or for a list
// (a value with commas) with an empty item.
std::optional<std::string> read_sets(const std::vector<std::string>& sets,
                                     std::map<std::string, std::string>& params) {
  for (const auto& set : sets) {
    auto equals = set.find('=');
    if (equals == std::string::npos || equals == 0)
      return "run: --set expects name=value, got '" + set + "'";
    const std::string value = set.substr(equals + 1);
    if (value.find(',') != std::string::npos &&
        (value.front() == ',' || value.back() == ',' || value.find(",,") != std::string::npos))
      return "run: --set " + set.substr(0, equals) +
             ": a list (comma-separated) must have no empty item, got '" + value + "'";
    params[set.substr(0, equals)] = value;
  }
  return std::nullopt;
}

// Script mode given batch-mode flags (hoplab my.lua --out o): they would reach the script as
// arguments and its files the current folder, so it is a usage error suggesting hoplab run.
std::optional<std::string> batch_flag_in_script_mode(const CommandLine& command) {
  for (const std::string& arg : command.script_args) {
    if (arg == "--") return std::nullopt;  // hoplab my.lua -- --out: the script's own arguments
    for (const char* flag : {"--out", "--set"}) {
      const std::string name = flag;
      if (arg == name || arg.compare(0, name.size() + 1, name + "=") == 0)
        return name + " is a batch-mode flag: hoplab run " + command.script +
               " --out DIR --set name=value (or hoplab " + command.script + " -- " + arg +
               " to pass it to the script)";
    }
  }
  return std::nullopt;
}

// hoplab run FILE.lua --out DIR --set ... [-- ARGS]: CLI11 parses the part before "--".
ParseResult parse_batch(std::vector<std::string> args) {
  CommandLine command;
  command.batch = true;
  auto dashes = std::find(args.begin(), args.end(), "--");
  if (dashes != args.end()) {
    command.script_args.assign(dashes + 1, args.end());
    args.erase(dashes, args.end());
  }
  CLI::App app{"hoplab run: batch mode for CI, CSV files under --out DIR", "hoplab run"};
  std::vector<std::string> sets;
  app.add_option("script", command.script, "the experiment script")->required();
  app.add_option("--out", command.out_dir, "folder for the output files (created)")->required();
  app.add_option("--set", sets, "name=value, readable in the script as params.name (a,b,c: a list)")
      ->type_name("NAME=VALUE")
      ->allow_extra_args(false);
  app.add_flag("--sandbox", command.sandbox,
               "no os.execute, io.open, io.popen, os.remove, debug, ...: the script writes "
               "through hoplab under --out only");
  app.footer("Arguments after -- go to the script (arg[1..]).");
  std::reverse(args.begin(), args.end());  // CLI11 takes them last first
  try {
    app.parse(args);
  } catch (const CLI::CallForHelp&) {
    return exit_with(app.help());
  } catch (const CLI::ParseError& error) {
    return usage_error("run: " + std::string(error.what()));
  }
  if (command.script.empty()) return usage_error("run: the script name is empty");
  if (command.out_dir.empty()) return usage_error("run: --out is empty");
  if (auto message = read_sets(sets, command.params)) return usage_error(*message);
  ParseResult result;
  result.command = std::move(command);
  return result;
}

}  // namespace

ParseResult parse_command_line(const std::vector<std::string>& args) {
  if (!args.empty() && args.front() == "run")
    return parse_batch(std::vector<std::string>(args.begin() + 1, args.end()));
  CommandLine command;
  std::size_t i = 0;
  for (; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--") {
      ++i;
      break;
    }
    if (arg.size() < 2 || arg[0] != '-') break;  // the script (or "-")
    if (arg == "-h" || arg == "--help") return exit_with(kUsage);
    if (arg == "-v" || arg == "--version") return exit_with(version_text());
    if (arg == "--dump-api") {
      command.dump_api = true;
    } else if (arg == "-i") {
      command.interactive = true;
    } else if (arg.compare(0, 2, "-e") == 0) {
      // -e CHUNK or -eCHUNK, as lua.c takes it; the chunk may start with "-".
      if (arg.size() > 2) {
        command.chunks.push_back(arg.substr(2));
      } else if (i + 1 < args.size()) {
        command.chunks.push_back(args[++i]);
      } else {
        return usage_error("-e needs a chunk");
      }
    } else {
      return usage_error("unknown option '" + arg + "'");
    }
  }
  if (i < args.size()) {
    // An empty name would read as "no script" (the REPL or standard input).
    if (args[i].empty()) return usage_error("the script name is empty");
    command.script = args[i];
    command.script_args.assign(args.begin() + static_cast<std::ptrdiff_t>(i) + 1, args.end());
    if (auto message = batch_flag_in_script_mode(command)) return usage_error(*message);
  }
  ParseResult result;
  result.command = std::move(command);
  return result;
}

}  // namespace hoplab::cli
