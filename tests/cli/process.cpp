#include "process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <stdexcept>

extern char** environ;

namespace hoplab::test {

ProcessResult run_hoplab(const std::vector<std::string>& args, const ProcessOptions& options) {
  int in[2], out[2], err[2];
  if (pipe(in) || pipe(out) || pipe(err)) throw std::runtime_error("pipe failed");
  pid_t pid = fork();
  if (pid == 0) {
    if (options.signal_group) setpgid(0, 0);
    dup2(in[0], 0);
    dup2(out[1], 1);
    dup2(err[1], 2);
    for (int fd : {in[0], in[1], out[0], out[1], err[0], err[1]}) close(fd);
    if (!options.working_directory.empty() && chdir(options.working_directory.c_str()) != 0)
      _exit(127);
    for (const auto& entry : options.env) putenv(const_cast<char*>(entry.c_str()));
    const char* program = options.program.empty() ? HOPLAB_EXE : options.program.c_str();
    std::vector<char*> argv{const_cast<char*>(program)};
    for (const auto& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
    argv.push_back(nullptr);
    execve(program, argv.data(), environ);
    _exit(127);
  }
  close(in[0]);
  close(out[1]);
  close(err[1]);
  signal(SIGPIPE, SIG_IGN);
  auto send = [&](const std::string& text) {
    if (!text.empty() && write(in[1], text.data(), text.size()) < 0) { /* child may have exited */
    }
  };
  send(options.input);
  int stdin_fd = in[1];
  if (options.hold_stdin <= 0) {
    close(stdin_fd);
    stdin_fd = -1;
  }

  ProcessResult result;
  auto start = std::chrono::steady_clock::now();
  bool signalled = options.sigint_after < 0;
  bool armed = options.signal_on_output.empty() && options.signal_on_file.empty();
  double armed_at = 0;
  pollfd fds[2] = {{out[0], POLLIN, 0}, {err[0], POLLIN, 0}};
  int open_streams = 2;
  while (open_streams > 0) {
    int ready = poll(fds, 2, 10);
    double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    struct stat info;
    const bool marked = options.signal_on_file.empty()
                            ? result.out.find(options.signal_on_output) != std::string::npos
                            : stat(options.signal_on_file.c_str(), &info) == 0;
    if (!signalled && !armed && marked) {
      armed = true;
      armed_at = elapsed;
    }
    if (!signalled && armed && elapsed >= armed_at + options.sigint_after) {
      kill(options.signal_group ? -pid : pid, options.signal_number);
      signalled = true;
    }
    if (stdin_fd >= 0 && elapsed >= options.hold_stdin) {
      send(options.input_after_hold);
      close(stdin_fd);
      stdin_fd = -1;
    }
    if (elapsed > 60) kill(pid, SIGKILL);  // a hung child fails the test instead of the suite
    if (ready <= 0) continue;
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP))) continue;
      char buffer[4096];
      ssize_t n = read(fds[i].fd, buffer, sizeof buffer);
      if (n > 0) {
        (i == 0 ? result.out : result.err).append(buffer, static_cast<std::size_t>(n));
      } else {
        close(fds[i].fd);
        fds[i].fd = -1;
        --open_streams;
      }
    }
  }
  int status = 0;
  waitpid(pid, &status, 0);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return result;
}

}  // namespace hoplab::test
