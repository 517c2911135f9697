#pragma once
// A progress bar for long computations, drawn on a stream (stderr) from one thread:
//   hop.sweep [##########..........]  52%  130/250  0:07 left
// On a terminal it redraws one line in place; on anything else it prints a line at each tenth.
// In `automatic` mode it draws only on a terminal and only once the work has run for a second.
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <string>

namespace hoplab {

class ProgressBar {
 public:
  enum class Mode { automatic, always, never };
  ProgressBar(std::string label, Mode mode, std::FILE* stream = stderr);
  ~ProgressBar();  // ends the line if one was drawn
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void update(std::size_t done, std::size_t total);

 private:
  std::string label_;
  Mode mode_;
  std::FILE* stream_;
  bool terminal_;
  bool drawn_ = false;
  int last_tenth_ = -1;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace hoplab
