#pragma once
// Animations of a run (run_scene.hpp) written to a file chosen by its extension:
// - .svg  an animated SVG (SMIL, discrete frames at the trace rows' own times) that plays in
//         any browser, looping;
// - .html the self-contained viewer: one file with its script inline and no network use; the
//         animation with play/pause, a time slider, step-by-hop buttons and a speed menu, and
//         plots of the trace whose cursor follows it, and a page API for tests (README);
// - .gif  an animated GIF drawn by gnuplot's gif terminal (Debian gnuplot-nox);
// - .mp4  that GIF's frames encoded as H.264 by ffmpeg (Debian ffmpeg).
// Time runs at `speed` times real time. The trace is decimated for display only: frames are
// trace rows (every phase change kept), never resampled values.
#include <string>

#include "hoplab/view/run_scene.hpp"

namespace hoplab {

enum class AnimationFormat { svg, html, gif, mp4 };
// From the extension (.svg, .html or .htm, .gif, .mp4); InputError("out", ...) otherwise.
AnimationFormat animation_format(const std::string& path);

struct AnimationOptions {
  double speed = 1.0;  // run seconds per second shown; 1 is real time, in (0, 100]
  double fps = 30.0;   // frames per second shown (SVG, GIF and MP4), in [1, 100]
  int width = 960;     // pixels of the animation (the HTML viewer puts its plots below)
  int height = 420;
};
// InputError("speed" | "fps" | "width" | "height", ...) on a bad field.
void validate(const AnimationOptions& options);

// The run time between frames an output needs: speed / fps for SVG, GIF and MP4; for the HTML
// viewer, whose speed can be lowered to 0.1x in the page, min(speed, 1) / 240.
double frame_interval(AnimationFormat format, const AnimationOptions& options);

std::string svg_animation(const RunScene& scene, const AnimationOptions& options);
std::string html_viewer(const RunScene& scene, const AnimationOptions& options);
// The gnuplot script that draws the GIF into `gif_path` (one plot per frame).
std::string gif_script(const RunScene& scene, const AnimationOptions& options,
                       const std::string& gif_path);

// InputError("out", ...) unless `path` names a file in an existing, writable folder (and is
// not itself a folder).
void check_output_path(const std::string& path);

// Checks the extension and the path, builds the scene with the format's frame interval and
// writes `path` atomically (temporary + rename: never a partial file). gnuplot's failures are
// std::runtime_error.
void write_animation(const RunInput& run, const AnimationOptions& options, const std::string& path);

}  // namespace hoplab
