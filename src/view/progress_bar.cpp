#include "hoplab/view/progress_bar.hpp"

#include <unistd.h>

#include <cmath>

namespace hoplab {
namespace {

std::string format_duration(double seconds) {
  long s = std::lround(seconds);
  char text[32];
  std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
  return text;
}

}  // namespace

ProgressBar::ProgressBar(std::string label, Mode mode, std::FILE* stream)
    : label_(std::move(label)),
      mode_(mode),
      stream_(stream),
      terminal_(isatty(fileno(stream)) == 1),
      start_(std::chrono::steady_clock::now()) {}

ProgressBar::~ProgressBar() {
  if (drawn_ && terminal_) {
    std::fputc('\n', stream_);
    std::fflush(stream_);
  }
}

void ProgressBar::update(std::size_t done, std::size_t total) {
  if (mode_ == Mode::never || total == 0) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (mode_ == Mode::automatic && (!terminal_ || elapsed < 1.0)) return;
  const double fraction = static_cast<double>(done) / static_cast<double>(total);
  const int tenth = static_cast<int>(fraction * 10);
  if (!terminal_ && tenth == last_tenth_) return;
  last_tenth_ = tenth;

  constexpr int kWidth = 20;
  const int filled = static_cast<int>(fraction * kWidth);
  std::string bar = std::string(filled, '#') + std::string(kWidth - filled, '.');
  std::string left = done > 0 && done < total
                         ? "  " + format_duration(elapsed * (1 - fraction) / fraction) + " left"
                         : "  " + format_duration(elapsed);
  std::fprintf(stream_, "%s%s [%s] %3d%%  %zu/%zu%s%s", terminal_ ? "\r" : "", label_.c_str(),
               bar.c_str(), static_cast<int>(fraction * 100), done, total, left.c_str(),
               terminal_ ? "\033[K" : "\n");
  std::fflush(stream_);
  drawn_ = true;
}

}  // namespace hoplab
