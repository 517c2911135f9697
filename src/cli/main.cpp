// hoplab: the command line. Modes: the REPL, scripts (hoplab FILE.lua ARGS..., -e CHUNK, -),
// and batch mode for CI (hoplab run FILE.lua --out DIR --set name=value).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "hoplab/cli/command_line.hpp"
#include "hoplab/core/mpi.hpp"
#include "hoplab/core/version.hpp"
#include "hoplab/lua/runtime.hpp"
#include "repl.hpp"

namespace {

namespace fs = std::filesystem;
using hoplab::lua::RunStatus;

constexpr int kExitError = 1;
using hoplab::cli::kExitUsage;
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

// "2 files written under OUT (a.csv, fig/b.png)", then ", 1 outside it (/tmp/c.csv)" for the
// absolute paths a script chose.
std::string written_summary(const hoplab::lua::RunContext& context, const std::string& out_dir) {
  std::string under, outside;
  std::size_t n_under = 0, n_outside = 0;
  for (const std::string& path : context.written) {
    if (context.under_out_dir(path)) {
      under +=
          (n_under++ ? ", " : "") + fs::path(path).lexically_relative(context.out_dir).string();
    } else {
      outside += (n_outside++ ? ", " : "") + path;
    }
  }
  std::string text = std::to_string(n_under) + (n_under == 1 ? " file" : " files") +
                     " written under " + out_dir + (n_under ? " (" + under + ")" : "");
  if (n_outside) text += ", " + std::to_string(n_outside) + " outside it (" + outside + ")";
  return text;
}

// Batch mode: --out DIR must be a folder we can write; --set values become params.
int run_batch(const std::string& program, const hoplab::cli::CommandLine& line,
              const std::string& command) {
  const std::string& out_dir = line.out_dir;
  std::error_code error;
  // A script that cannot be read makes no --out folder (issue 24: an empty one was left).
  const bool from_stdin = line.script == "-";
  if (!from_stdin &&
      (!fs::is_regular_file(line.script, error) || access(line.script.c_str(), R_OK) != 0))
    return usage_error("run: cannot open " + line.script + " (" +
                       (error ? error.message() : std::string("not a readable file")) + ")");
  fs::create_directories(out_dir, error);
  if (!error && (!fs::is_directory(out_dir, error) || access(out_dir.c_str(), W_OK) != 0))
    error = std::make_error_code(std::errc::permission_denied);
  if (error) return usage_error("run: --out " + out_dir + " cannot be written: " + error.message());

  hoplab::lua::Runtime runtime({fs::absolute(out_dir), command, {}});
  runtime.context().writes_files = hoplab::mpi::rank() == 0;
  runtime.set_params(line.params);
  runtime.set_args(program, line.script, line.script_args);
  auto start = std::chrono::steady_clock::now();
  RunStatus status = runtime.run_file(line.script, line.script_args);
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (hoplab::mpi::rank() == 0)  // one summary for the job; the other ranks wrote nothing
    std::fprintf(stderr, "hoplab run: %s %s in %.2f s, %s\n", line.script.c_str(),
                 status == RunStatus::ok ? "finished" : "FAILED", seconds,
                 written_summary(runtime.context(), out_dir).c_str());
  return exit_code(status);
}

// Script modes: -e chunks, then the script, then the REPL (-i, or nothing else to do on a tty).
int run_script(const std::string& program, const hoplab::cli::CommandLine& line,
               const std::string& command) {
  hoplab::lua::Runtime runtime({{}, command, {}});
  runtime.context().writes_files = hoplab::mpi::rank() == 0;
  runtime.set_args(program, line.script, line.script_args);
  for (const auto& chunk : line.chunks) {
    RunStatus status = runtime.run_chunk(chunk, "=(command line)");
    if (status != RunStatus::ok) return exit_code(status);
  }
  bool interactive = line.interactive;
  bool stdin_is_tty = isatty(STDIN_FILENO);
  if (!line.script.empty()) {
    RunStatus status = runtime.run_file(line.script, line.script_args);
    if (status != RunStatus::ok) return exit_code(status);
  } else if (line.chunks.empty() && !interactive) {
    if (!stdin_is_tty) return exit_code(runtime.run_file("-", {}));
    interactive = true;
  }
  if (interactive) {
    if (stdin_is_tty)
      std::printf("hoplab %s  (help() for help, Ctrl-D to leave)\n", hoplab::kVersion);
    hoplab::lua::run_repl(runtime, {stdin_is_tty, stdin_is_tty ? history_path() : ""});
  }
  return 0;
}

int run(int argc, char** argv) {
  const std::string program = argv[0];
  const std::string command = command_line(argc, argv);
  hoplab::cli::ParseResult parsed =
      hoplab::cli::parse_command_line(std::vector<std::string>(argv + 1, argv + argc));
  if (!parsed.command) {
    std::fputs(parsed.output.c_str(), stdout);
    if (!parsed.error.empty()) std::fprintf(stderr, "%s\n", parsed.error.c_str());
    return parsed.exit_code;
  }
  try {
    if (parsed.command->batch) return run_batch(program, *parsed.command, command);
    return run_script(program, *parsed.command, command);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "hoplab: %s\n", error.what());
    return kExitError;
  }
}

}  // namespace

// Under mpirun or srun every rank runs the same command (core/mpi.hpp); otherwise MPI is never
// started.
int main(int argc, char** argv) {
  try {
    hoplab::mpi::Session mpi(&argc, &argv);
    const int status = run(argc, argv);
    mpi.end(status);
    return status;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "hoplab: %s\n", error.what());
    return kExitError;
  }
}
