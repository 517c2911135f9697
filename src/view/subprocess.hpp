#pragma once
// Runs a helper program (gnuplot) without a shell: argv as given, stdin from /dev/null, stdout
// and stderr collected.
#include <string>
#include <vector>

namespace hoplab::detail {

struct ProgramOutcome {
  bool succeeded = false;  // exited with status 0
  std::string output;      // its stdout and stderr, cut to the last 600 characters
};

// std::runtime_error when argv[0] cannot be started ("NAME not found on PATH (install_hint)").
ProgramOutcome run_program(const std::vector<std::string>& argv, const std::string& install_hint);

// A private temporary folder, removed with everything in it when this goes out of scope.
class TemporaryFolder {
 public:
  TemporaryFolder();
  ~TemporaryFolder();
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace hoplab::detail
