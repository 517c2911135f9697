#include "scene_layout.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hoplab::detail {

PixelMap pixel_map(const RunScene& scene, int width, int height) {
  PixelMap map;
  map.margin = 10;
  const double span_y = scene.y_max - scene.y_min, span_x = scene.x_max - scene.x_min;
  map.scale = (height - 2 * map.margin) / span_y;
  map.x0 = scene.x_min;
  map.y_top = scene.y_max;
  map.content_width = span_x * map.scale + 2 * map.margin;
  if (map.content_width < width) {  // the whole run fits: centre it
    map.x0 -= (width - map.content_width) / 2 / map.scale;
    map.content_width = width;
  }
  return map;
}

double camera_left(const PixelMap& map, double cog_x, int width) {
  const double left = map.px(cog_x) - 0.4 * width;
  return std::clamp(left, 0.0, std::max(0.0, map.content_width - width));
}

std::string fixed(double value, int decimals) {
  if (!std::isfinite(value)) return "nan";
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  std::string s = text;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

std::string hop_title(const SceneHop& hop) {
  std::string text = "hop " + std::to_string(hop.number);
  const HopSummary& s = hop.summary;
  if (std::isfinite(s.alpha)) text += "  alpha " + fixed(s.alpha * 180 / M_PI, 2) + " deg";
  if (std::isfinite(s.dE) && s.dE != 0) text += "  dE " + fixed(s.dE, 1) + " J";
  return text;
}

std::string hop_detail(const SceneHop& hop) {
  const HopSummary& s = hop.summary;
  if (!s.ok) return s.failure.empty() ? "failed" : s.failure;
  if (!std::isfinite(s.apex_y)) return "";
  char text[96];
  std::snprintf(text, sizeof text, "apex %.3f m at %.3f m/s", s.apex_y, s.apex_vx);
  return text;
}

std::string failure_text(const RunScene& scene) {
  std::string text = scene.failure.empty() ? "failed" : scene.failure;
  if (!scene.reason.empty()) text += ": " + scene.reason;
  return text;
}

}  // namespace hoplab::detail
