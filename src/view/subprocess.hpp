#pragma once
// Runs a helper program (gnuplot, ffmpeg) without a shell: argv as given, found on PATH, stdin
// from /dev/null, stdout and stderr collected. The helper never outlives hoplab: it leads its
// own process group (so a terminal's Ctrl-C reaches hoplab, which decides), gets SIGKILL when
// hoplab dies (PR_SET_PDEATHSIG, also for kill -9), and its group is killed and the helper
// reaped at Ctrl-C (which then throws hoplab::Interrupted), at SIGTERM and SIGHUP (through
// core/signal_cleanup.hpp, before the process dies of the signal) and when waiting fails.
#include <string>
#include <vector>

#include "hoplab/core/signal_cleanup.hpp"

namespace hoplab::detail {

struct ProgramOutcome {
  bool succeeded = false;  // exited with status 0
  std::string output;      // its stdout and stderr, cut to the last 600 characters
};

// std::runtime_error when argv[0] cannot be started ("NAME not found on PATH (install_hint)").
ProgramOutcome run_program(const std::vector<std::string>& argv, const std::string& install_hint);

// A private temporary folder, removed with everything in it when this goes out of scope, or at
// SIGTERM and SIGHUP (core/signal_cleanup.hpp: its files, one level).
class TemporaryFolder {
 public:
  TemporaryFolder();
  ~TemporaryFolder();
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  SignalCleanup cleanup_;
};

}  // namespace hoplab::detail
