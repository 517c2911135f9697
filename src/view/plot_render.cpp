// Runs gnuplot on a plot's script and moves the finished image into place.
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/signal_cleanup.hpp"
#include "hoplab/view/plot.hpp"
#include "subprocess.hpp"

namespace hoplab {
namespace {

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// A file created by mkstemps from `pattern` (XXXXXX, then `suffix`), removed when this goes out
// of scope (or at SIGTERM/SIGHUP, core/signal_cleanup.hpp) unless released.
class TemporaryFile {
 public:
  explicit TemporaryFile(const std::string& pattern, const std::string& suffix = "") {
    std::vector<char> name(pattern.begin(), pattern.end());
    name.insert(name.end(), suffix.begin(), suffix.end());
    name.push_back('\0');
    int fd = mkstemps(name.data(), static_cast<int>(suffix.size()));
    if (fd < 0)
      throw std::runtime_error(std::string("cannot create ") + pattern + ": " +
                               std::strerror(errno));
    close(fd);
    path_ = name.data();
    cleanup_ = SignalCleanup::remove(path_);
  }
  ~TemporaryFile() {
    if (!path_.empty()) unlink(path_.c_str());
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  const std::string& path() const { return path_; }
  void release() {
    cleanup_.release();
    path_.clear();
  }

 private:
  std::string path_;
  SignalCleanup cleanup_;
};

std::string temporary_folder() {
  const char* folder = std::getenv("TMPDIR");
  return folder && *folder ? folder : "/tmp";
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Whether `text`, less trailing white space, ends with `tail`.
bool ends_with_trimmed(const std::string& text, const std::string& tail) {
  std::size_t end = text.find_last_not_of(" \t\r\n");
  return end != std::string::npos && end + 1 >= tail.size() &&
         text.compare(end + 1 - tail.size(), tail.size(), tail) == 0;
}

// gnuplot exits 0 even when it could not finish the file (a full disk): a PNG is whole when it
// has the signature and ends with the IEND chunk, an SVG when it ends with its closing tag, a
// PDF when it starts with %PDF- and ends with %%EOF.
bool image_complete(const std::string& image, const std::string& path) {
  if (ends_with(path, ".svg")) return ends_with_trimmed(image, "</svg>");
  if (ends_with(path, ".pdf"))
    return image.rfind("%PDF-", 0) == 0 && ends_with_trimmed(image, "%%EOF");
  static const std::string signature("\x89PNG\r\n\x1a\n", 8);
  static const std::string iend("\0\0\0\0IEND\xae\x42\x60\x82", 12);
  return image.size() >= signature.size() + iend.size() &&
         image.compare(0, signature.size(), signature) == 0 &&
         image.compare(image.size() - iend.size(), iend.size(), iend) == 0;
}

// gnuplot's complaint, trimmed to a few lines.
std::string gnuplot_message(const std::string& log) {
  std::string text = log;
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  constexpr std::size_t kLimit = 600;
  if (text.size() > kLimit) text = "..." + text.substr(text.size() - kLimit);
  return text.empty() ? "(no message)" : text;
}

std::string terminal_name(const std::string& path) {
  if (ends_with(path, ".pdf")) return "pdfcairo";
  return ends_with(path, ".svg") ? "svg" : "pngcairo";
}

}  // namespace

void render_plot(const PlotSpec& spec, const std::string& path) {
  // ".svg" alone is a hidden file without an extension (issue 27: "the disk may be full").
  if ((!ends_with(path, ".png") && !ends_with(path, ".svg") && !ends_with(path, ".pdf")) ||
      std::filesystem::path(path).extension().empty())
    throw InputError("out", "a file name ending in .png, .svg or .pdf", "\"" + path + "\"");
  // gnuplot gets an absolute path: `set output '|cmd'` would open a pipe to a command.
  std::filesystem::path target = std::filesystem::absolute(path);
  std::filesystem::path folder = target.parent_path();
  // The image is drawn into a temporary next to the target, so the rename is atomic; it keeps
  // the extension, which selects gnuplot's terminal.
  TemporaryFile image((folder / ("." + target.filename().string() + ".tmp-XXXXXX")).string(),
                      target.extension().string());
  const std::string script_text = gnuplot_script(spec, image.path());
  TemporaryFile script(temporary_folder() + "/hoplab-plot-XXXXXX");
  {
    std::ofstream out(script.path());
    out << script_text;
    if (!out.flush())
      throw std::runtime_error("cannot write " + script.path() + ": " + std::strerror(errno));
  }
  const detail::ProgramOutcome outcome =
      detail::run_program({"gnuplot", script.path()},
                          "install the Debian package gnuplot-nox, e.g. with scripts/setup");
  if (!outcome.succeeded &&
      outcome.output.find("unknown or ambiguous terminal") != std::string::npos)
    throw std::runtime_error("this gnuplot has no " + terminal_name(path) + " terminal for " +
                             path +
                             " (Debian's gnuplot-nox has it; gnuplot --version and "
                             "'set terminal' in gnuplot list what this one has)");
  if (!outcome.succeeded)
    throw std::runtime_error(std::string("gnuplot failed on ") + path + ": " +
                             gnuplot_message(outcome.output));
  struct stat info {};
  if (stat(image.path().c_str(), &info) != 0 || info.st_size == 0)
    throw std::runtime_error(std::string("gnuplot wrote no image for ") + path + ": " +
                             gnuplot_message(outcome.output));
  if (!image_complete(read_text(image.path()), path))
    throw std::runtime_error("gnuplot wrote an incomplete image for " + path +
                             " (the disk may be full): " + gnuplot_message(outcome.output));
  chmod(image.path().c_str(), 0644);  // mkstemp made it private
  if (std::rename(image.path().c_str(), path.c_str()) != 0)
    throw std::runtime_error(std::string("cannot write ") + path + ": " + std::strerror(errno));
  image.release();
}

}  // namespace hoplab
