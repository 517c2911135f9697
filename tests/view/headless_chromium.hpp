#pragma once
// Headless Chromium driven over the DevTools protocol on a pipe (--remote-debugging-pipe: the
// browser reads commands on fd 3 and writes replies and events on fd 4, each message a JSON text
// ended by a NUL byte). No network, no npm: the Debian package chromium and this file. It opens
// pages in a fixed viewport, evaluates JavaScript, takes PNG screenshots and collects what went
// wrong on the page (exceptions, console errors, log errors) and every URL the page requested.
#include <sys/types.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace hoplab::test {

class HeadlessChromium {
 public:
  // The browser: $HOPLAB_CHROMIUM, else /usr/bin/chromium; nullopt when it is not there.
  static std::optional<std::string> find();

  // Starts it with a new empty profile; its stderr goes to `log`. Throws std::runtime_error.
  HeadlessChromium(const std::string& executable, const std::filesystem::path& log);
  ~HeadlessChromium();  // Browser.close, then SIGKILL if it has not exited within 5 s
  HeadlessChromium(const HeadlessChromium&) = delete;
  HeadlessChromium& operator=(const HeadlessChromium&) = delete;

  // A new tab of width x height CSS pixels (device scale 1) showing `url`, loaded; page_errors()
  // and requested_urls() then report on this page only.
  void open(const std::string& url, int width, int height);
  // The value of a JavaScript expression (returnByValue); throws with the page's exception.
  nlohmann::json evaluate(const std::string& expression);
  std::string screenshot_png();  // the PNG bytes of the viewport

  const std::vector<std::string>& page_errors() const { return errors_; }
  const std::vector<std::string>& requested_urls() const { return urls_; }

 private:
  nlohmann::json command(const std::string& method, const nlohmann::json& params = {},
                         bool in_page = true);
  nlohmann::json next_message(double timeout_s);
  void record_event(const nlohmann::json& message);

  pid_t pid_ = -1;
  int to_browser_ = -1, from_browser_ = -1;
  std::filesystem::path profile_;
  std::string session_;
  std::string buffer_;
  long next_id_ = 1;
  bool loaded_ = false;
  std::vector<std::string> errors_, urls_;
};

// An RGBA image decoded with libpng.
struct RgbaImage {
  int width = 0, height = 0;
  std::vector<unsigned char> pixels;  // row-major RGBA
  // {r, g, b} at (x, y); {-1, -1, -1} outside.
  std::array<int, 3> at(double x, double y) const;
};
RgbaImage decode_png(const std::string& bytes);  // throws std::runtime_error

// "#1f5fbf" -> {31, 95, 191}.
std::array<int, 3> hex_color(const std::string& hex);
bool near_color(const std::array<int, 3>& a, const std::array<int, 3>& b, int tolerance);

}  // namespace hoplab::test
