// hoplab: the command line. Modes: the REPL, scripts (hoplab FILE.lua ARGS..., -e CHUNK, -),
// and batch mode for CI (hoplab run FILE.lua --out DIR --set name=value).
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <system_error>
#include <vector>

#include "hoplab/core/version.hpp"
#include "hoplab/lua/repl.hpp"
#include "hoplab/lua/runtime.hpp"

namespace {

namespace fs = std::filesystem;
using hoplab::lua::RunStatus;

constexpr int kExitError = 1;
constexpr int kExitUsage = 2;
constexpr int kExitInterrupted = 130;  // 128 + SIGINT, as shells report it

int exit_code(RunStatus status) {
  switch (status) {
    case RunStatus::ok:
      return 0;
    case RunStatus::error:
      return kExitError;
    case RunStatus::interrupted:
      return kExitInterrupted;
    case RunStatus::cannot_open:
      return kExitUsage;
  }
  return kExitError;
}

// The command as typed, quoted where needed, for CSV sidecars.
std::string command_line(int argc, char** argv) {
  std::string text;
  for (int i = 0; i < argc; ++i) {
    std::string word = argv[i];
    bool plain = !word.empty() && word.find_first_not_of(
                                      "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                      "0123456789-_./=:,+@%") == std::string::npos;
    if (!plain) {
      std::string quoted = "'";
      for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
      word = quoted + "'";
    }
    text += (i ? " " : "") + word;
  }
  return text;
}

std::string history_path() {
  const char* home = std::getenv("HOME");
  return home ? (fs::path(home) / ".hoplab_history").string() : std::string();
}

int usage_error(const std::string& message) {
  std::fprintf(stderr, "hoplab: %s\n", message.c_str());
  return kExitUsage;
}

// Batch mode: --out DIR must be a folder we can write; --set values become params.
int run_batch(const std::string& program, const std::string& script, const std::string& out_dir,
              const std::vector<std::string>& sets, const std::vector<std::string>& args,
              const std::string& command) {
  std::map<std::string, std::string> params;
  for (const auto& set : sets) {
    auto equals = set.find('=');
    if (equals == std::string::npos || equals == 0)
      return usage_error("run: --set expects name=value, got '" + set + "'");
    params[set.substr(0, equals)] = set.substr(equals + 1);
  }
  std::error_code error;
  fs::create_directories(out_dir, error);
  if (!error && (!fs::is_directory(out_dir, error) || access(out_dir.c_str(), W_OK) != 0))
    error = std::make_error_code(std::errc::permission_denied);
  if (error) return usage_error("run: --out " + out_dir + " cannot be written: " + error.message());

  hoplab::lua::Runtime runtime({fs::absolute(out_dir), command, {}});
  runtime.set_params(params);
  runtime.set_args(program, script, args);
  auto start = std::chrono::steady_clock::now();
  RunStatus status = runtime.run_file(script, args);
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto& written = runtime.context().written;
  std::fprintf(stderr, "hoplab run: %s %s in %.2f s, %zu file%s written under %s\n", script.c_str(),
               status == RunStatus::ok ? "finished" : "FAILED", seconds, written.size(),
               written.size() == 1 ? "" : "s", out_dir.c_str());
  return exit_code(status);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string program = argv[0];
  const std::string command = command_line(argc, argv);

  CLI::App app{"hoplab " + std::string(hoplab::kVersion) +
                   ": spring-mass (SLIP) running experiments with an embedded Lua 5.4",
               "hoplab"};
  app.footer(
      "Modes:\n"
      "  hoplab                         interactive REPL (prompt hop> ; help() inside)\n"
      "  hoplab FILE.lua [ARGS...]      run a script; arg[1..] = ARGS\n"
      "      e.g. hoplab examples/quickstart.lua\n"
      "  hoplab -e 'CHUNK'              run a chunk\n"
      "      e.g. hoplab -e 'print(hop.deg(17.8))'\n"
      "  hoplab -                       run a script read from standard input\n"
      "  hoplab -i                      REPL even on a pipe: printf '1+1\\n' | hoplab -i\n"
      "  hoplab run FILE.lua --out DIR --set name=value ...\n"
      "                                 batch mode for CI: CSV under DIR, params.name = value\n"
      "      e.g. hoplab run examples/quickstart.lua --out out/quickstart --set steps=5\n"
      "Exit status: 0 success, 1 Lua error, 2 usage error or missing script, 130 Ctrl-C.\n");
  app.prefix_command();
  app.set_version_flag("-v,--version", std::string("hoplab ") + hoplab::kVersion);

  std::vector<std::string> chunks;
  bool interactive = false;
  app.add_option("-e", chunks, "run CHUNK (may be repeated)")->type_name("CHUNK");
  app.add_flag("-i", interactive, "enter the REPL (after any script or chunk)");

  auto* run = app.add_subcommand("run", "batch mode: run FILE.lua writing CSV under --out DIR");
  std::string batch_script, out_dir;
  std::vector<std::string> sets, batch_args;
  run->add_option("script", batch_script, "the experiment script")->required();
  run->add_option("--out", out_dir, "folder for the CSV files (created)")->required();
  run->add_option("--set", sets, "name=value, readable in the script as params.name")
      ->type_name("NAME=VALUE");
  run->add_option("args", batch_args, "arguments for the script (after --)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    int code = app.exit(error);
    return code == 0 ? 0 : kExitUsage;
  }

  try {
    if (*run) return run_batch(program, batch_script, out_dir, sets, batch_args, command);

    std::vector<std::string> rest = app.remaining();
    hoplab::lua::Runtime runtime({{}, command, {}});
    std::string script = rest.empty() ? std::string() : rest.front();
    std::vector<std::string> script_args(rest.empty() ? rest.begin() : rest.begin() + 1,
                                         rest.end());
    runtime.set_args(program, script, script_args);

    for (const auto& chunk : chunks) {
      RunStatus status = runtime.run_chunk(chunk, "=(command line)");
      if (status != RunStatus::ok) return exit_code(status);
    }
    bool stdin_is_tty = isatty(STDIN_FILENO);
    if (!script.empty()) {
      RunStatus status = runtime.run_file(script, script_args);
      if (status != RunStatus::ok) return exit_code(status);
    } else if (chunks.empty() && !interactive) {
      if (!stdin_is_tty) return exit_code(runtime.run_file("-", {}));
      interactive = true;
    }
    if (interactive) {
      if (stdin_is_tty)
        std::printf("hoplab %s  (help() for help, Ctrl-D to leave)\n", hoplab::kVersion);
      hoplab::lua::run_repl(runtime, {stdin_is_tty, stdin_is_tty ? history_path() : ""});
    }
    return 0;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "hoplab: %s\n", error.what());
    return kExitError;
  }
}
