#include "subprocess.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/interrupt.hpp"
#include "hoplab/core/signal_cleanup.hpp"

namespace hoplab::detail {
namespace {

std::string temporary_base() {
  const char* base = std::getenv("TMPDIR");
  return base && *base ? base : "/tmp";
}

// The child's side of the fork: only async-signal-safe calls until exec. Its errno goes to
// `report` (close-on-exec, so a started program closes it unwritten).
[[noreturn]] void exec_child(char* const* argv, const char* log, pid_t parent, int report) {
  setpgid(0, 0);
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(127);  // hoplab died before the line above
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
  const int in = open("/dev/null", O_RDONLY), out = open(log, O_WRONLY | O_TRUNC);
  if (in < 0 || out < 0 || dup2(in, STDIN_FILENO) < 0 || dup2(out, STDOUT_FILENO) < 0 ||
      dup2(out, STDERR_FILENO) < 0) {
    const int error = errno;
    (void)!write(report, &error, sizeof error);
    _exit(127);
  }
  execvp(argv[0], argv);
  const int error = errno;
  (void)!write(report, &error, sizeof error);
  _exit(127);
}

// The started helper: killed with its process group and reaped unless it was waited for.
class Child {
 public:
  Child(const std::vector<std::string>& argv, const std::string& log,
        const std::string& install_hint);
  ~Child() {
    if (pid_ > 0) kill_and_reap();
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  // Its wait status; Ctrl-C kills it and throws Interrupted.
  int wait(const std::string& name);

 private:
  // Reaped: nothing to kill, now or at a signal (its pid may be another process's soon).
  void forget() {
    on_signal_.release();
    pid_ = -1;
  }
  void kill_and_reap() {
    kill(-pid_, SIGKILL);
    while (waitpid(pid_, nullptr, 0) < 0 && errno == EINTR) {
    }
    forget();
  }

  pid_t pid_ = -1;
  SignalCleanup on_signal_;
};

Child::Child(const std::vector<std::string>& argv, const std::string& log,
             const std::string& install_hint) {
  std::vector<std::string> args = argv;
  std::vector<char*> pointers;
  for (std::string& arg : args) pointers.push_back(arg.data());
  pointers.push_back(nullptr);
  int report[2];
  if (pipe2(report, O_CLOEXEC) != 0)
    throw std::runtime_error("cannot run " + args[0] + ": " + std::strerror(errno));
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid == 0) exec_child(pointers.data(), log.c_str(), parent, report[1]);
  close(report[1]);
  if (pid < 0) {
    close(report[0]);
    throw std::runtime_error("cannot run " + args[0] + ": " + std::strerror(errno));
  }
  setpgid(pid, pid);  // also here, so the group exists before anything kills it
  pid_ = pid;
  on_signal_ = SignalCleanup::kill_group(pid);
  int error = 0;
  ssize_t got;
  while ((got = read(report[0], &error, sizeof error)) < 0 && errno == EINTR) {
  }
  close(report[0]);
  if (got <= 0) return;  // the exec succeeded
  kill_and_reap();
  if (error == ENOENT)
    throw std::runtime_error(args[0] + " not found on PATH (" + install_hint + ")");
  throw std::runtime_error("cannot run " + args[0] + ": " + std::strerror(error));
}

int Child::wait(const std::string& name) {
  int status = 0;
  for (;;) {
    const pid_t done = waitpid(pid_, &status, WNOHANG);
    if (done == pid_) break;
    if (done < 0 && errno != EINTR)
      throw std::runtime_error("waiting for " + name + ": " + std::strerror(errno));
    if (interrupt_requested()) {
      kill_and_reap();
      throw Interrupted();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  forget();
  return status;
}

// A file for the helper's output, removed when this goes out of scope or at a signal.
class LogFile {
 public:
  LogFile() {
    std::string pattern = temporary_base() + "/hoplab-helper-XXXXXX";
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    const int fd = mkstemp(name.data());
    if (fd < 0) throw std::runtime_error("cannot create " + pattern + ": " + std::strerror(errno));
    close(fd);
    path_ = name.data();
    cleanup_ = SignalCleanup::remove(path_);
  }
  ~LogFile() { unlink(path_.c_str()); }
  LogFile(const LogFile&) = delete;
  LogFile& operator=(const LogFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  SignalCleanup cleanup_;
};

}  // namespace

TemporaryFolder::TemporaryFolder() {
  std::string pattern = temporary_base() + "/hoplab-view-XXXXXX";
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  if (!mkdtemp(name.data()))
    throw std::runtime_error("cannot create a temporary folder " + pattern + ": " +
                             std::strerror(errno));
  path_ = name.data();
  cleanup_ = SignalCleanup::remove_folder(path_);
}

TemporaryFolder::~TemporaryFolder() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

ProgramOutcome run_program(const std::vector<std::string>& argv, const std::string& install_hint) {
  LogFile log;
  const int status = [&] {
    Child child(argv, log.path(), install_hint);
    return child.wait(argv[0]);
  }();
  std::ifstream in(log.path());
  std::ostringstream text;
  text << in.rdbuf();
  ProgramOutcome outcome{WIFEXITED(status) && WEXITSTATUS(status) == 0, text.str()};
  constexpr std::size_t kLimit = 600;
  if (outcome.output.size() > kLimit)
    outcome.output = "..." + outcome.output.substr(outcome.output.size() - kLimit);
  return outcome;
}

}  // namespace hoplab::detail
