#include "scene_json.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "scene_layout.hpp"
#include "viewer_assets.hpp"

namespace hoplab::detail {
namespace {

using Member = ViewPoint SceneFrame::*;

std::string points_json(const std::vector<SceneFrame>& frames, Member member) {
  std::vector<double> flat;
  flat.reserve(2 * frames.size());
  for (const SceneFrame& f : frames) {
    flat.push_back((f.*member).x);
    flat.push_back((f.*member).y);
  }
  return json_fixed(flat, 5);
}

std::string reference_json(const std::vector<SceneFrame>& frames) {
  std::vector<double> flat;
  bool any = false;
  for (const SceneFrame& f : frames) {
    any = any || f.reference.has_value();
    flat.push_back(f.reference ? f.reference->x : NAN);
    flat.push_back(f.reference ? f.reference->y : NAN);
  }
  return any ? json_fixed(flat, 5) : "null";
}

std::string hops_json(const RunScene& scene) {
  std::string out = "[";
  for (const SceneHop& hop : scene.hops) {
    out += (out.size() > 1 ? "," : "");
    out += "{\"n\":" + std::to_string(hop.number) + ",\"t\":" + fixed(hop.t_start, 9) +
           ",\"td\":" + (hop.t_touchdown ? fixed(*hop.t_touchdown, 9) : "null") +
           ",\"fx\":" + (hop.t_touchdown ? fixed(hop.touchdown_foot.x, 5) : "null") +
           ",\"ok\":" + (hop.summary.ok ? "true" : "false") +
           ",\"title\":" + json_string(hop_title(hop)) +
           ",\"detail\":" + json_string(hop_detail(hop)) + "}";
  }
  return out + "]";
}

std::string plots_json(const RunScene& scene) {
  std::string out = "[";
  for (const ScenePlot& plot : scene.plots) {
    out += (out.size() > 1 ? "," : "");
    out += "{\"title\":" + json_string(plot.title) + ",\"xlabel\":" + json_string(plot.x_label) +
           ",\"ylabel\":" + json_string(plot.y_label) +
           ",\"time\":" + (plot.against_time ? "true" : "false") +
           ",\"x\":" + json_significant(plot.x, 6) + ",\"curves\":[";
    for (std::size_t i = 0; i < plot.curves.size(); ++i)
      out += std::string(i ? "," : "") + "{\"name\":" + json_string(plot.curves[i].name) +
             ",\"y\":" + json_significant(plot.curves[i].y, 4) + "}";
    out += "],\"cx\":" + json_significant(plot.cursor_x, 4) +
           ",\"cy\":" + json_significant(plot.cursor_y, 4) + "}";
  }
  return out + "]";
}

std::string style_json() {
  namespace c = colors;
  return std::string("{\"sky\":\"") + c::sky + "\",\"ground_fill\":\"" + c::ground_fill +
         "\",\"ground_line\":\"" + c::ground_line + "\",\"leg\":\"" + c::leg + "\",\"body\":\"" +
         c::body + "\",\"joint\":\"" + c::joint + "\",\"spring\":\"" + c::spring + "\",\"cog\":\"" +
         c::cog + "\",\"ghost\":\"" + c::ghost + "\",\"path\":\"" + c::path + "\",\"label\":\"" +
         c::label + "\",\"failure\":\"" + c::failure + "\"}";
}

std::string sizes_json() {
  return "{\"leg\":" + fixed(kLegWidth, 2) + ",\"joint\":" + fixed(kJointRadius, 2) +
         ",\"cog\":" + fixed(kCogRadius, 2) + ",\"mass\":" + fixed(kMassRadius, 2) +
         ",\"body_half_width\":" + fixed(kBodyHalfWidth, 4) +
         ",\"body_half_height\":" + fixed(kBodyHalfHeight, 4) + "}";
}

}  // namespace

std::string json_string(const std::string& text) {
  std::string quoted =
      nlohmann::json(text).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  for (std::size_t i = 0; i < quoted.size(); ++i) {
    if (quoted[i] == '<' && i + 1 < quoted.size() && quoted[i + 1] == '/')
      out += "<\\";
    else
      out += quoted[i];
  }
  return out;
}

std::string json_fixed(const std::vector<double>& values, int decimals) {
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i)
    out += (i ? "," : "") + (std::isfinite(values[i]) ? fixed(values[i], decimals) : "null");
  return out + "]";
}

std::string json_significant(const std::vector<double>& values, int digits) {
  std::string out = "[";
  char text[40];
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) out += ",";
    if (!std::isfinite(values[i])) {
      out += "null";
      continue;
    }
    std::snprintf(text, sizeof text, "%.*g", digits, values[i]);
    out += text;
  }
  return out + "]";
}

std::string run_json(const RunScene& scene, const AnimationOptions& options) {
  std::vector<double> t, hop, stance, terrain;
  for (const SceneFrame& f : scene.frames) {
    t.push_back(f.t);
    hop.push_back(f.hop);
    stance.push_back(f.stance ? 1 : 0);
  }
  for (const ViewPoint& v : scene.terrain) terrain.insert(terrain.end(), {v.x, v.y});
  const bool leg = scene.body == BodyKind::articulated_leg;
  return std::string("{\"title\":") + json_string(scene.title) + ",\"body\":\"" +
         body_kind_name(scene.body) + "\",\"ok\":" + (scene.ok ? "true" : "false") +
         ",\"failure\":" + json_string(scene.failure) + ",\"reason\":" + json_string(scene.reason) +
         ",\"failure_text\":" + json_string(scene.ok ? "" : failure_text(scene)) +
         ",\"speed\":" + fixed(options.speed, 6) + ",\"width\":" + std::to_string(options.width) +
         ",\"height\":" + std::to_string(options.height) +
         ",\"bounds\":" + json_fixed({scene.x_min, scene.x_max, scene.y_min, scene.y_max}, 5) +
         ",\"style\":" + style_json() + ",\"sizes\":" + sizes_json() +
         ",\"t\":" + json_fixed(t, 9) + ",\"hop\":" + json_fixed(hop, 0) +
         ",\"stance\":" + json_fixed(stance, 0) +
         ",\"cog\":" + points_json(scene.frames, &SceneFrame::cog) +
         ",\"foot\":" + points_json(scene.frames, &SceneFrame::foot) +
         (leg ? ",\"hip\":" + points_json(scene.frames, &SceneFrame::hip) +
                    ",\"knee\":" + points_json(scene.frames, &SceneFrame::knee)
              : std::string()) +
         ",\"ref\":" + reference_json(scene.frames) + ",\"terrain\":" + json_fixed(terrain, 5) +
         ",\"hops\":" + hops_json(scene) + ",\"plots\":" + plots_json(scene) + "}";
}

std::string viewer_page(const std::string& title, const std::string& data_json) {
  std::string escaped_title;
  for (char c : title.empty() ? std::string("hoplab viewer") : title) {
    if (c == '<')
      escaped_title += "&lt;";
    else if (c == '&')
      escaped_title += "&amp;";
    else
      escaped_title += c;
  }
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
         escaped_title + "</title>\n<style>\n" + kViewerStyle + "</style>\n</head>\n<body>\n" +
         "<div id=\"hoplab\"></div>\n<script type=\"application/json\" id=\"hoplab-data\">" +
         data_json + "</script>\n<script>\n" + kViewerScript + "</script>\n</body>\n</html>\n";
}

}  // namespace hoplab::detail
