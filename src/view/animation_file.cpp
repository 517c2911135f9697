// Writing an animation: the format from the extension, the checks made before any work, and the
// atomic write of the finished file.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "hoplab/core/atomic_file.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/view/animation.hpp"
#include "subprocess.hpp"

namespace hoplab {
namespace {

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string shown_path(const std::string& path) {
  return "\"" + path + "\"";
}

void write_text(const std::string& path, const std::string& text) {
  write_files_atomically({{path, [&](std::FILE* file) {
                             if (std::fwrite(text.data(), 1, text.size(), file) != text.size())
                               throw std::runtime_error("cannot write " + path + ": " +
                                                        std::strerror(errno));
                           }}});
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

// The bytes of the file `made` that a helper program wrote; its message when it failed.
std::string program_result(const detail::ProgramOutcome& outcome, const std::string& made,
                           const char* program, const std::string& path) {
  std::string bytes = read_bytes(made);
  if (!outcome.succeeded || bytes.empty())
    throw std::runtime_error(std::string(program) + " failed to draw " + path + ": " +
                             (outcome.output.empty() ? "(no message)" : outcome.output));
  return bytes;
}

// gnuplot draws the GIF in `folder`; returns its path there.
std::string draw_gif(const RunScene& scene, const AnimationOptions& options,
                     const detail::TemporaryFolder& folder, const std::string& path) {
  const std::string gif = folder.path() + "/run.gif", script = folder.path() + "/run.gp";
  {
    std::ofstream out(script);
    out << gif_script(scene, options, gif);
    if (!out.flush())
      throw std::runtime_error("cannot write " + script + ": " + std::strerror(errno));
  }
  program_result(detail::run_program({"gnuplot", script},
                                     "install the Debian package "
                                     "gnuplot-nox, e.g. with scripts/setup"),
                 gif, "gnuplot", path);
  return gif;
}

// gnuplot draws into a private folder; the finished GIF is then written atomically.
void write_gif(const RunScene& scene, const AnimationOptions& options, const std::string& path) {
  detail::TemporaryFolder folder;
  write_text(path, read_bytes(draw_gif(scene, options, folder, path)));
}

// The GIF's frames, re-encoded by ffmpeg as H.264 in an MP4 (even frame sizes, yuv420p so every
// player shows it, the index at the front), then written atomically.
void write_mp4(const RunScene& scene, const AnimationOptions& options, const std::string& path) {
  detail::TemporaryFolder folder;
  const std::string gif = draw_gif(scene, options, folder, path);
  const std::string mp4 = folder.path() + "/run.mp4";
  const detail::ProgramOutcome outcome = detail::run_program(
      {"ffmpeg", "-nostdin", "-loglevel", "error", "-i", gif, "-an", "-c:v", "libx264", "-pix_fmt",
       "yuv420p", "-vf", "scale=trunc(iw/2)*2:trunc(ih/2)*2", "-movflags", "+faststart", mp4},
      "install the Debian package ffmpeg (apt-get install ffmpeg; scripts/setup --tests "
      "installs it)");
  write_text(path, program_result(outcome, mp4, "ffmpeg", path));
}

}  // namespace

AnimationFormat animation_format(const std::string& path) {
  std::string lower = path;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ends_with(lower, ".svg")) return AnimationFormat::svg;
  if (ends_with(lower, ".html") || ends_with(lower, ".htm")) return AnimationFormat::html;
  if (ends_with(lower, ".gif")) return AnimationFormat::gif;
  if (ends_with(lower, ".mp4")) return AnimationFormat::mp4;
  throw InputError("out", "a file name ending in .html, .svg, .gif or .mp4", shown_path(path));
}

void validate(const AnimationOptions& o) {
  if (!(o.speed > 0 && o.speed <= 100))
    throw InputError("speed", "in (0, 100] (1 is real time)", format_number(o.speed));
  if (!(o.fps >= 1 && o.fps <= 100))
    throw InputError("fps", "in [1, 100] frames per second", format_number(o.fps));
  if (o.width < 200 || o.width > 4000)
    throw InputError("width", "a whole number of pixels in [200, 4000]", std::to_string(o.width));
  if (o.height < 100 || o.height > 4000)
    throw InputError("height", "a whole number of pixels in [100, 4000]", std::to_string(o.height));
}

// The scene's rows: for a GIF or MP4 at least half an output frame apart, so that every output
// frame finds a row of its own (rows a whole frame apart, anchored at touchdowns and lift-offs,
// can leave an output frame between two rows, which then repeats the previous image, and the
// encoders drop the repeat).
double frame_interval(AnimationFormat format, const AnimationOptions& options) {
  if (format == AnimationFormat::html) return std::min(options.speed, 1.0) / 240;
  return 0.5 * options.speed / options.fps;
}

void check_output_path(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code error;
  if (target.filename().empty() || fs::is_directory(target, error))
    throw InputError("out", "a file name, not a folder", shown_path(path));
  if (!fs::is_directory(folder, error))
    throw InputError("out", "a file in an existing folder",
                     shown_path(path) + " (no folder " + folder.string() + ")");
  if (access(folder.c_str(), W_OK | X_OK) != 0)
    throw InputError("out", "a file in a folder that can be written",
                     shown_path(path) + " (" + folder.string() + " is not writable)");
}

void write_animation(const RunInput& run, const AnimationOptions& options,
                     const std::string& path) {
  const AnimationFormat format = animation_format(path);
  validate(options);
  check_output_path(path);
  SceneOptions scene_options;
  scene_options.frame_interval = frame_interval(format, options);
  const RunScene scene = build_run_scene(run, scene_options);
  if (format == AnimationFormat::gif)
    write_gif(scene, options, path);
  else if (format == AnimationFormat::mp4)
    write_mp4(scene, options, path);
  else
    write_text(path, format == AnimationFormat::svg ? svg_animation(scene, options)
                                                    : html_viewer(scene, options));
}

}  // namespace hoplab
