#pragma once
// How a scene is laid out in pixels (SVG and GIF; the HTML viewer's script does the same), its
// colours, and the text of its labels.
#include <string>

#include "hoplab/view/run_scene.hpp"

namespace hoplab::detail {

// World (m) to content pixels, y down: the scene's height fills the image; a run wider than the
// image is panned by a camera that follows the CoG.
struct PixelMap {
  double scale = 1;  // px per m
  double x0 = 0;     // world x at content pixel `margin`
  double y_top = 0;  // world y at content pixel `margin`
  double margin = 10;
  double content_width = 0;  // px
  double px(double x) const { return margin + (x - x0) * scale; }
  double py(double y) const { return margin + (y_top - y) * scale; }
};
PixelMap pixel_map(const RunScene& scene, int width, int height);

// Left edge (content px) of a camera `width` wide that keeps the CoG at 40 % of the view.
double camera_left(const PixelMap& map, double cog_x, int width);

namespace colors {
inline constexpr const char* sky = "#f4f7fb";
inline constexpr const char* ground_fill = "#d9c9a3";
inline constexpr const char* ground_line = "#6b5434";
inline constexpr const char* leg = "#1f5fbf";  // thigh and shank (the browser test looks for it)
inline constexpr const char* body = "#44546a";
inline constexpr const char* joint = "#ffffff";
inline constexpr const char* spring = "#e08a00";
inline constexpr const char* cog = "#111111";
inline constexpr const char* ghost = "#8c8c8c";
inline constexpr const char* path = "#a0a0a0";
inline constexpr const char* label = "#333333";
inline constexpr const char* failure = "#d62728";
}  // namespace colors

// Pixel sizes of the drawing.
inline constexpr double kLegWidth = 6, kJointRadius = 4.5, kCogRadius = 6, kMassRadius = 11;
inline constexpr double kBodyHalfWidth = 0.07, kBodyHalfHeight = 0.035;  // m, the main body box

// "hop 2  alpha 17.30 deg  dE 0.0 J" and "apex 0.500 m at 2.500 m/s" (or the failure).
std::string hop_title(const SceneHop& hop);
std::string hop_detail(const SceneHop& hop);
// "fall: the CoG reached the ground" (or just the failure name).
std::string failure_text(const RunScene& scene);

// Numbers for SVG, JSON and gnuplot text: fixed decimals with trailing zeros cut ("0.5", "-3").
std::string fixed(double value, int decimals);

}  // namespace hoplab::detail
