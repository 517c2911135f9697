// hoplab: the command line. Modes: the REPL, scripts (hoplab FILE.lua ARGS..., -e CHUNK, -),
// and batch mode for CI (hoplab run FILE.lua --out DIR --set name=value).
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "hoplab/cli/command_line.hpp"
#include "hoplab/core/version.hpp"
#include "hoplab/engine/mpi.hpp"
#include "hoplab/lua/api_reference.hpp"
#include "hoplab/lua/runtime.hpp"
#include "hoplab/lua/sandbox.hpp"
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

// ~/.hoplab_history, or "" (no history) with a warning when it exists but is not a regular file:
// reading /dev/zero never ends and a FIFO blocks until a writer comes (issue 27).
std::string history_path() {
  const char* home = std::getenv("HOME");
  if (!home) return {};
  const std::string path = (fs::path(home) / ".hoplab_history").string();
  struct stat info {};
  if (stat(path.c_str(), &info) == 0 && !S_ISREG(info.st_mode)) {
    std::fprintf(stderr, "hoplab: warning: %s is not a regular file; history is not kept\n",
                 path.c_str());
    return {};
  }
  return path;
}

int usage_error(const std::string& message) {
  std::fprintf(stderr, "hoplab: %s\n", message.c_str());
  return kExitUsage;
}

// "2 files written by hoplab under OUT (a.csv, fig/b.png)", then ", 1 outside it (/tmp/c.csv)" for
// the absolute paths a script chose.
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
  // Only hoplab's writers are counted: a script is trusted code, and what it does through os or
  // io is its own (hoplab run --sandbox removes those).
  std::string text = std::to_string(n_under) + (n_under == 1 ? " file" : " files") +
                     " written by hoplab under " + out_dir + (n_under ? " (" + under + ")" : "");
  if (n_outside) text += ", " + std::to_string(n_outside) + " outside it (" + outside + ")";
  return text;
}

// The outermost folder of `dir` that does not exist yet ("o" for o/a/b when none exists), or ""
// when `dir` exists: what create_directories(dir) makes.
fs::path first_missing(const fs::path& dir) {
  std::error_code error;
  fs::path missing;
  for (fs::path p = fs::absolute(dir, error); !p.empty() && !fs::exists(p, error);
       p = p.parent_path()) {
    missing = p;
    if (p == p.parent_path()) break;
  }
  return missing;
}

// A failed run leaves no output folder it created and wrote nothing into (issue 24).
void remove_if_no_files(const fs::path& created) {
  std::error_code error;
  if (created.empty() || !fs::is_directory(created, error)) return;
  for (auto it = fs::recursive_directory_iterator(created, error);
       !error && it != fs::recursive_directory_iterator(); it.increment(error))
    if (!it->is_directory(error)) return;
  if (!error) fs::remove_all(created, error);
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
  const fs::path created = first_missing(out_dir);
  fs::create_directories(out_dir, error);
  if (!error && (!fs::is_directory(out_dir, error) || access(out_dir.c_str(), W_OK) != 0))
    error = std::make_error_code(std::errc::permission_denied);
  if (error) return usage_error("run: --out " + out_dir + " cannot be written: " + error.message());

  hoplab::lua::RunContext context;
  context.out_dir = fs::absolute(out_dir);
  context.command_line = command;
  context.confined = line.sandbox;  // absolute paths refused too
  context.writes_files = hoplab::mpi::rank() == 0;
  hoplab::lua::Runtime runtime(std::move(context));
  if (line.sandbox) hoplab::lua::remove_system_access(runtime.state());
  runtime.set_params(line.params);
  runtime.set_args(program, line.script, line.script_args);
  auto start = std::chrono::steady_clock::now();
  RunStatus status = runtime.run_file(line.script, line.script_args);
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (hoplab::mpi::rank() == 0) {  // one summary for the job; the other ranks wrote nothing
    std::fprintf(stderr, "hoplab run: %s %s in %.2f s, %s\n", line.script.c_str(),
                 status == RunStatus::ok ? "finished" : "FAILED", seconds,
                 written_summary(runtime.context(), out_dir).c_str());
    if (status != RunStatus::ok) remove_if_no_files(created);
  }
  return exit_code(status);
}

// Script modes: -e chunks, then the script, then the REPL (-i, or nothing else to do on a tty).
int run_script(const std::string& program, const hoplab::cli::CommandLine& line,
               const std::string& command) {
  hoplab::lua::Runtime runtime({{}, command, {}});
  if (line.dump_api) {
    std::fputs(hoplab::lua::api_reference(runtime.state()).c_str(), stdout);
    return 0;
  }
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

// Under mpirun or srun every rank runs the same command (engine/mpi.hpp); otherwise MPI is never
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
