#include "headless_chromium.hpp"

#include <fcntl.h>
#include <png.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace hoplab::test {
namespace {

constexpr double kCommandTimeout = 15;  // s

std::string base64_decode(const std::string& text) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  std::string out;
  int bits = 0;
  unsigned buffer = 0;  // at most the last 14 bits matter
  for (char c : text) {
    const int v = value(c);
    if (v < 0) continue;
    buffer = ((buffer << 6) | static_cast<unsigned>(v)) & 0xFFFFu;
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((buffer >> bits) & 0xFF);
    }
  }
  return out;
}

std::string make_profile() {
  const char* base = std::getenv("TMPDIR");
  std::string pattern = std::string(base && *base ? base : "/tmp") + "/hoplab-chromium-XXXXXX";
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  if (!mkdtemp(name.data())) throw std::runtime_error("cannot create a browser profile folder");
  return name.data();
}

}  // namespace

std::optional<std::string> HeadlessChromium::find() {
  const char* chosen = std::getenv("HOPLAB_CHROMIUM");
  const std::string path = chosen && *chosen ? chosen : "/usr/bin/chromium";
  if (access(path.c_str(), X_OK) != 0) return std::nullopt;
  return path;
}

HeadlessChromium::HeadlessChromium(const std::string& executable, const std::filesystem::path& log)
    : profile_(make_profile()) {
  int commands[2], replies[2];
  if (pipe2(commands, O_CLOEXEC) != 0 || pipe2(replies, O_CLOEXEC) != 0)
    throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_adddup2(&actions, commands[0], 3);
  posix_spawn_file_actions_adddup2(&actions, replies[1], 4);
  std::vector<std::string> args = {executable,
                                   "--headless",
                                   "--no-sandbox",
                                   "--disable-gpu",
                                   "--disable-quic",
                                   "--no-first-run",
                                   "--disable-background-networking",
                                   "--disable-component-update",
                                   "--disable-sync",
                                   "--hide-scrollbars",
                                   "--mute-audio",
                                   "--user-data-dir=" + profile_.string(),
                                   "--remote-debugging-pipe",
                                   "about:blank"};
  std::vector<char*> argv;
  for (std::string& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);
  const int error = posix_spawn(&pid_, executable.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(commands[0]);
  close(replies[1]);
  to_browser_ = commands[1];
  from_browser_ = replies[0];
  if (error != 0) {
    pid_ = -1;
    throw std::runtime_error("cannot start " + executable + ": " + std::strerror(error));
  }
}

HeadlessChromium::~HeadlessChromium() {
  if (pid_ > 0) {
    try {
      command("Browser.close", {}, false);
    } catch (...) {
    }
    close(to_browser_);
    int status = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (waitpid(pid_, &status, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() > deadline) {
        kill(pid_, SIGKILL);
        waitpid(pid_, &status, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    close(from_browser_);
  }
  std::error_code ignored;
  std::filesystem::remove_all(profile_, ignored);
}

nlohmann::json HeadlessChromium::next_message(double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::milliseconds(static_cast<long>(timeout_s * 1000));
  for (;;) {
    const std::size_t end = buffer_.find('\0');
    if (end != std::string::npos) {
      nlohmann::json message = nlohmann::json::parse(buffer_.substr(0, end));
      buffer_.erase(0, end + 1);
      return message;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) throw std::runtime_error("chromium did not answer in time");
    pollfd fd{from_browser_, POLLIN, 0};
    if (poll(&fd, 1, static_cast<int>(left.count())) <= 0) continue;
    char chunk[1 << 16];
    const ssize_t got = read(from_browser_, chunk, sizeof chunk);
    if (got <= 0) throw std::runtime_error("chromium closed its DevTools pipe");
    buffer_.append(chunk, static_cast<std::size_t>(got));
  }
}

void HeadlessChromium::record_event(const nlohmann::json& message) {
  if (message.value("sessionId", "") != session_) return;  // another (earlier) page
  const std::string method = message.value("method", "");
  const nlohmann::json& p = message.contains("params") ? message["params"] : nlohmann::json();
  if (method == "Runtime.exceptionThrown")
    errors_.push_back("exception: " + p["exceptionDetails"].dump());
  else if (method == "Runtime.consoleAPICalled" &&
           (p.value("type", "") == "error" || p.value("type", "") == "warning"))
    errors_.push_back("console." + p.value("type", "") + ": " + p["args"].dump());
  else if (method == "Log.entryAdded" && p["entry"].value("level", "") == "error")
    errors_.push_back("log: " + p["entry"].value("text", ""));
  else if (method == "Network.requestWillBeSent")
    urls_.push_back(p["request"].value("url", ""));
  else if (method == "Page.loadEventFired")
    loaded_ = true;
}

nlohmann::json HeadlessChromium::command(const std::string& method, const nlohmann::json& params,
                                         bool in_page) {
  const long id = next_id_++;
  nlohmann::json message = {{"id", id},
                            {"method", method},
                            {"params", params.is_null() ? nlohmann::json::object() : params}};
  if (in_page) message["sessionId"] = session_;
  const std::string text = message.dump() + '\0';
  for (std::size_t sent = 0; sent < text.size();) {
    const ssize_t n = write(to_browser_, text.data() + sent, text.size() - sent);
    if (n <= 0) throw std::runtime_error("cannot write to chromium's DevTools pipe");
    sent += static_cast<std::size_t>(n);
  }
  for (;;) {
    nlohmann::json reply = next_message(kCommandTimeout);
    if (reply.value("id", -1L) != id) {
      record_event(reply);
      continue;
    }
    if (reply.contains("error"))
      throw std::runtime_error(method + " failed: " + reply["error"].dump());
    return reply["result"];
  }
}

void HeadlessChromium::open(const std::string& url, int width, int height) {
  const std::string target =
      command("Target.createTarget", {{"url", "about:blank"}}, false)["targetId"];
  session_ = command("Target.attachToTarget", {{"targetId", target}, {"flatten", true}},
                     false)["sessionId"];
  errors_.clear();
  urls_.clear();
  for (const char* domain : {"Runtime.enable", "Log.enable", "Page.enable", "Network.enable"})
    command(domain);
  command("Emulation.setDeviceMetricsOverride",
          {{"width", width}, {"height", height}, {"deviceScaleFactor", 1}, {"mobile", false}});
  loaded_ = false;
  command("Page.navigate", {{"url", url}});
  while (!loaded_) record_event(next_message(kCommandTimeout));
}

nlohmann::json HeadlessChromium::evaluate(const std::string& expression) {
  nlohmann::json result =
      command("Runtime.evaluate", {{"expression", expression}, {"returnByValue", true}});
  if (result.contains("exceptionDetails"))
    throw std::runtime_error("the page threw on `" + expression +
                             "`: " + result["exceptionDetails"].dump());
  return result["result"].value("value", nlohmann::json());
}

std::string HeadlessChromium::screenshot_png() {
  return base64_decode(command("Page.captureScreenshot", {{"format", "png"}})["data"]);
}

std::array<int, 3> RgbaImage::at(double x, double y) const {
  const int i = static_cast<int>(std::floor(x)), j = static_cast<int>(std::floor(y));
  if (i < 0 || j < 0 || i >= width || j >= height) return {-1, -1, -1};
  const std::size_t k = 4 * (static_cast<std::size_t>(j) * static_cast<std::size_t>(width) +
                             static_cast<std::size_t>(i));
  return {pixels[k], pixels[k + 1], pixels[k + 2]};
}

RgbaImage decode_png(const std::string& bytes) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, bytes.data(), bytes.size()))
    throw std::runtime_error(std::string("not a PNG: ") + image.message);
  image.format = PNG_FORMAT_RGBA;
  RgbaImage out;
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  out.pixels.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, out.pixels.data(), 0, nullptr)) {
    png_image_free(&image);
    throw std::runtime_error(std::string("cannot decode the PNG: ") + image.message);
  }
  return out;
}

std::array<int, 3> hex_color(const std::string& hex) {
  const long value = std::strtol(hex.c_str() + 1, nullptr, 16);
  return {static_cast<int>((value >> 16) & 0xFF), static_cast<int>((value >> 8) & 0xFF),
          static_cast<int>(value & 0xFF)};
}

bool near_color(const std::array<int, 3>& a, const std::array<int, 3>& b, int tolerance) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(a[k] - b[k]) > tolerance) return false;
  return true;
}

}  // namespace hoplab::test
