// The animated GIF of a run, drawn by gnuplot's gif terminal (libgd): one plot per frame at an
// even frame rate, each showing the scene frame current at that time, with the same layout as
// the SVG (scene_layout.hpp): margins at the image edges, so world metres map to pixels the
// same way.
#include <cmath>
#include <sstream>

#include "hoplab/core/errors.hpp"
#include "hoplab/view/animation.hpp"
#include "scene_layout.hpp"

namespace hoplab {
namespace {

using detail::fixed;

constexpr int kMaxGifFrames = 5000;

std::string point_text(const ViewPoint& p) {
  return fixed(p.x, 5) + " " + fixed(p.y, 5) + "\n";
}

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// The index of the scene frame shown at run time t (the last frame at or before it).
std::size_t frame_at(const RunScene& scene, double t, std::size_t from) {
  while (from + 1 < scene.frames.size() && scene.frames[from + 1].t <= t + 1e-12) ++from;
  return from;
}

void header(std::ostringstream& s, const RunScene& scene, const AnimationOptions& options,
            const detail::PixelMap& map, int delay, const std::string& gif_path) {
  s << "set terminal gif animate delay " << delay << " loop 0 optimize size " << options.width
    << "," << options.height << " background '" << detail::colors::sky << "'\n"
    << "set output " << quoted(gif_path) << "\n"
    << "set lmargin at screen 0\nset rmargin at screen 1\nset tmargin at screen 1\n"
    << "set bmargin at screen 0\nunset border\nunset tics\nunset key\n";
  const double bottom = map.y_top - (options.height - map.margin) / map.scale;
  s << "set yrange [" << fixed(bottom, 6) << ":" << fixed(map.y_top + map.margin / map.scale, 6)
    << "]\n$ground << EOD\n";
  for (const ViewPoint& v : scene.terrain) s << point_text(v);
  s << "EOD\n$cog << EOD\n";
  for (const SceneFrame& f : scene.frames) s << point_text(f.cog);
  s << "EOD\n";
}

// Hop labels of the hops started by frame i, and the failure once the run has ended.
void labels(std::ostringstream& s, const RunScene& scene, const SceneFrame& f, bool last) {
  s << "unset label\nset label 1 "
    << quoted("t = " + fixed(f.t, 3) + " s") + " at graph 0.01, graph 0.03 tc rgb '#333333'\n";
  int tag = 2;
  const double top = scene.y_max - 0.03;
  for (const SceneHop& hop : scene.hops) {
    if (hop.t_start > f.t) break;
    const double x = hop.t_touchdown ? hop.touchdown_foot.x : scene.frames.back().cog.x;
    const char* color = hop.summary.ok ? detail::colors::label : detail::colors::failure;
    s << "set label " << tag++ << " "
      << quoted(detail::hop_title(hop) + "\n" + detail::hop_detail(hop)) << " at " << fixed(x, 5)
      << "," << fixed(top, 5) << " center tc rgb '" << color << "'\n";
  }
  if (last && !scene.ok)
    s << "set label " << tag << " " << quoted("X " + detail::failure_text(scene)) << " at "
      << fixed(f.cog.x, 5) << "," << fixed(f.cog.y + 0.05, 5) << " center tc rgb '"
      << detail::colors::failure << "'\n";
}

// The main body's box around the hip (closed outline, filled).
std::string body_box(const ViewPoint& hip) {
  const double w = detail::kBodyHalfWidth, h = detail::kBodyHalfHeight;
  std::string text;
  for (auto [dx, dy] : {std::pair{-w, -h}, {w, -h}, {w, h}, {-w, h}, {-w, -h}})
    text += point_text({hip.x + dx, hip.y + dy});
  return text + "e\n";
}

void frame_plot(std::ostringstream& s, const RunScene& scene, std::size_t i, double bottom) {
  namespace c = detail::colors;
  const SceneFrame& f = scene.frames[i];
  const bool leg = scene.body == BodyKind::articulated_leg;
  s << "plot $ground with filledcurves above y=" << fixed(bottom, 6) << " fc rgb '"
    << c::ground_fill << "', $ground with lines lc rgb '" << c::ground_line << "' lw 2"
    << ", $cog every ::0::" << i << " with lines lc rgb '" << c::path << "' lw 1";
  if (f.reference) s << ", '-' with points pt 7 ps 1.6 lc rgb '" << c::ghost << "'";
  if (leg) s << ", '-' with filledcurves closed fc rgb '" << c::body << "'";
  s << ", '-' with lines lc rgb '" << c::spring << "' lw 1"
    << ", '-' with lines lc rgb '" << c::leg << "' lw " << (leg ? 4 : 3)
    << ", '-' with points pt 7 ps " << (leg ? 1.4 : 2.6) << " lc rgb '" << c::cog << "'\n";
  if (f.reference) s << point_text(*f.reference) << "e\n";
  if (leg) s << body_box(f.hip);
  s << point_text(f.cog) << point_text(f.foot) << "e\n";
  if (leg)
    s << point_text(f.hip) << point_text(f.knee) << point_text(f.foot) << "e\n";
  else
    s << point_text(f.cog) << point_text(f.foot) << "e\n";
  s << point_text(f.cog) << "e\n";
}

}  // namespace

std::string gif_script(const RunScene& scene, const AnimationOptions& options,
                       const std::string& gif_path) {
  validate(options);
  const detail::PixelMap map = detail::pixel_map(scene, options.width, options.height);
  const int delay = std::max(1, static_cast<int>(std::lround(100.0 / options.fps)));  // 1/100 s
  const double step = delay / 100.0 * options.speed;  // run time between frames
  const double span = scene.t_end() - scene.t_begin();
  const double count = std::floor(span / step + 1e-9) + 1;
  if (count > kMaxGifFrames)
    throw InputError("fps",
                     "at most " + std::to_string(kMaxGifFrames) +
                         " GIF frames over the run (lower fps or raise speed)",
                     format_number(options.fps) + " (" + format_number(count) + " frames)");
  std::ostringstream s;
  header(s, scene, options, map, delay, gif_path);
  const double bottom = map.y_top - (options.height - map.margin) / map.scale;
  std::size_t shown = 0;
  const int frames = static_cast<int>(count);
  for (int k = 0; k < frames; ++k) {
    const bool last = k + 1 == frames;  // the last frame shows the end of the run
    shown = last ? scene.frames.size() - 1 : frame_at(scene, scene.t_begin() + k * step, shown);
    const double left = detail::camera_left(map, scene.frames[shown].cog.x, options.width);
    const double x_left = map.x0 + (left - map.margin) / map.scale;
    s << "set xrange [" << fixed(x_left, 6) << ":" << fixed(x_left + options.width / map.scale, 6)
      << "]\n";
    labels(s, scene, scene.frames[shown], last);
    frame_plot(s, scene, shown, bottom);
  }
  return s.str();
}

}  // namespace hoplab
