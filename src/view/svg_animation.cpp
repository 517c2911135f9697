// The animated SVG of a run: every moving attribute carries a SMIL <animate> with discrete
// values, one per frame, at the frames' own run times (keyTimes), looping with a one-second hold
// on the last frame. The root element records the pixel mapping (data-scale, data-x0,
// data-y-top, data-margin) and the timing (data-t0, data-duration, data-speed) so a reader can
// map the drawing back to the run.
#include <functional>
#include <sstream>

#include "hoplab/view/animation.hpp"
#include "scene_layout.hpp"

namespace hoplab {
namespace {

using detail::fixed;
using PointOf = std::function<ViewPoint(const SceneFrame&)>;

constexpr double kHold = 1.0;  // s the last frame stays before the loop restarts

std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

class SvgWriter {
 public:
  SvgWriter(const RunScene& scene, const AnimationOptions& options)
      : scene_(scene),
        options_(options),
        map_(detail::pixel_map(scene, options.width, options.height)) {
    const double shown = (scene.t_end() - scene.t_begin()) / options.speed;
    animated_ = scene.frames.size() > 1 && shown > 0;
    duration_ = animated_ ? shown + kHold : 0;
    for (const SceneFrame& f : scene.frames)
      key_times_ += (key_times_.empty() ? "" : ";") + fixed(key_time(f.t), 9);
  }

  std::string build() {
    header();
    ground();
    cog_path();
    if (scene_.body == BodyKind::articulated_leg)
      leg();
    else
      point_mass();
    labels();
    if (!scene_.ok) failure_mark();
    out_ << "</svg>\n";
    return out_.str();
  }

 private:
  double key_time(double t) const {
    return animated_ ? (t - scene_.t_begin()) / options_.speed / duration_ : 0.0;
  }
  std::string x(double value) const { return fixed(map_.px(value), 2); }
  std::string y(double value) const { return fixed(map_.py(value), 2); }

  // <animate> of `attribute` through `value(frame)` (nothing for a still picture).
  std::string animate(const char* attribute,
                      const std::function<std::string(const SceneFrame&)>& value) const {
    if (!animated_) return "";
    std::string values;
    for (const SceneFrame& f : scene_.frames) values += (values.empty() ? "" : ";") + value(f);
    return std::string("<animate attributeName=\"") + attribute + "\" dur=\"" +
           fixed(duration_, 6) + "s\" repeatCount=\"indefinite\" calcMode=\"discrete\" " +
           "keyTimes=\"" + key_times_ + "\" values=\"" + values + "\"/>";
  }
  // Visible from run time t on (hidden before).
  std::string appear_at(double t) const {
    if (!animated_ || t <= scene_.t_begin()) return "";
    return "<animate attributeName=\"opacity\" dur=\"" + fixed(duration_, 6) +
           "s\" repeatCount=\"indefinite\" calcMode=\"discrete\" keyTimes=\"0;" +
           fixed(key_time(t), 9) + "\" values=\"0;1\"/>";
  }

  void line(const char* id, const std::string& style, const PointOf& a, const PointOf& b) {
    const SceneFrame& f = scene_.frames.front();
    out_ << "<line id=\"" << id << "\" x1=\"" << x(a(f).x) << "\" y1=\"" << y(a(f).y) << "\" x2=\""
         << x(b(f).x) << "\" y2=\"" << y(b(f).y) << "\" " << style << ">"
         << animate("x1", [&](const SceneFrame& g) { return x(a(g).x); })
         << animate("y1", [&](const SceneFrame& g) { return y(a(g).y); })
         << animate("x2", [&](const SceneFrame& g) { return x(b(g).x); })
         << animate("y2", [&](const SceneFrame& g) { return y(b(g).y); }) << "</line>\n";
  }
  void circle(const char* id, double radius, const std::string& style, const PointOf& at) {
    const SceneFrame& f = scene_.frames.front();
    out_ << "<circle id=\"" << id << "\" cx=\"" << x(at(f).x) << "\" cy=\"" << y(at(f).y)
         << "\" r=\"" << fixed(radius, 2) << "\" " << style << ">"
         << animate("cx", [&](const SceneFrame& g) { return x(at(g).x); })
         << animate("cy", [&](const SceneFrame& g) { return y(at(g).y); }) << "</circle>\n";
  }

  void header();
  void ground();
  void cog_path();
  void ghost();
  void leg();
  void point_mass();
  void labels();
  void failure_mark();

  const RunScene& scene_;
  const AnimationOptions& options_;
  detail::PixelMap map_;
  bool animated_ = false;
  double duration_ = 0;  // s shown per loop
  std::string key_times_;
  std::ostringstream out_;
};

void SvgWriter::header() {
  const int w = options_.width, h = options_.height;
  const std::string view = [&](double left) {
    return fixed(left, 2) + " 0 " + std::to_string(w) + " " + std::to_string(h);
  }(detail::camera_left(map_, scene_.frames.front().cog.x, w));
  out_ << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
       << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\"" << h
       << "\" viewBox=\"" << view << "\" font-family=\"sans-serif\" font-size=\"12\""
       << " data-scale=\"" << fixed(map_.scale, 9) << "\" data-x0=\"" << fixed(map_.x0, 9)
       << "\" data-y-top=\"" << fixed(map_.y_top, 9) << "\" data-margin=\"" << fixed(map_.margin, 3)
       << "\" data-t0=\"" << fixed(scene_.t_begin(), 9) << "\" data-duration=\""
       << fixed(duration_, 9) << "\" data-speed=\"" << fixed(options_.speed, 9) << "\" data-body=\""
       << body_kind_name(scene_.body) << "\">\n";
  out_ << "<title>" << escaped(scene_.title.empty() ? "hoplab run" : scene_.title) << "</title>\n";
  if (map_.content_width > w)  // pan with the CoG
    out_ << animate("viewBox", [&](const SceneFrame& f) {
      return fixed(detail::camera_left(map_, f.cog.x, w), 2) + " 0 " + std::to_string(w) + " " +
             std::to_string(h);
    }) << "\n";
  out_ << "<rect x=\"0\" y=\"0\" width=\"" << fixed(map_.content_width, 2) << "\" height=\"" << h
       << "\" fill=\"" << detail::colors::sky << "\"/>\n";
}

void SvgWriter::ground() {
  std::string points;
  const double bottom = options_.height + 10.0;
  const double left = map_.px(scene_.x_min) - options_.width, right = map_.content_width + 10;
  auto clamp_x = [&](double px) { return std::clamp(px, left, right); };
  points += fixed(clamp_x(map_.px(scene_.terrain.front().x)), 2) + "," + fixed(bottom, 2);
  for (const ViewPoint& v : scene_.terrain)
    points += " " + fixed(clamp_x(map_.px(v.x)), 2) + "," + y(v.y);
  points += " " + fixed(clamp_x(map_.px(scene_.terrain.back().x)), 2) + "," + fixed(bottom, 2);
  out_ << "<polygon id=\"terrain\" points=\"" << points << "\" fill=\""
       << detail::colors::ground_fill << "\" stroke=\"" << detail::colors::ground_line
       << "\" stroke-width=\"2\"/>\n";
}

// The CoG path so far: the whole path, revealed by an animated dash offset.
void SvgWriter::cog_path() {
  std::string points;
  std::vector<double> length{0.0};
  for (std::size_t i = 0; i < scene_.frames.size(); ++i) {
    const ViewPoint& p = scene_.frames[i].cog;
    points += (i ? " " : "") + x(p.x) + "," + y(p.y);
    if (i > 0) {
      const ViewPoint& q = scene_.frames[i - 1].cog;
      length.push_back(length.back() +
                       std::hypot((p.x - q.x) * map_.scale, (p.y - q.y) * map_.scale));
    }
  }
  const double total = length.back() + 1;
  const SceneFrame* first = scene_.frames.data();
  out_ << "<polyline id=\"cog-path\" points=\"" << points << "\" fill=\"none\" stroke=\""
       << detail::colors::path << "\" stroke-width=\"1.5\" stroke-dasharray=\"" << fixed(total, 2)
       << " " << fixed(total, 2) << "\" stroke-dashoffset=\"" << fixed(animated_ ? total : 0, 2)
       << "\">"
       << animate("stroke-dashoffset",
                  [&](const SceneFrame& f) { return fixed(total - length[&f - first], 2); })
       << "</polyline>\n";
}

void SvgWriter::ghost() {
  bool any = false, all = true;
  for (const SceneFrame& f : scene_.frames) {
    if (f.reference)
      any = true;
    else
      all = false;
  }
  if (!any) return;
  auto at = [](const SceneFrame& f) { return f.reference ? *f.reference : f.cog; };
  const std::string style =
      "fill=\"" + std::string(detail::colors::ghost) + "\" fill-opacity=\"0.45\" stroke=\"none\"";
  const SceneFrame& f = scene_.frames.front();
  out_ << "<circle id=\"ghost\" cx=\"" << x(at(f).x) << "\" cy=\"" << y(at(f).y) << "\" r=\""
       << fixed(detail::kCogRadius + 1, 2) << "\" " << style
       << (f.reference ? "" : " opacity=\"0\"") << ">"
       << animate("cx", [&](const SceneFrame& g) { return x(at(g).x); })
       << animate("cy", [&](const SceneFrame& g) { return y(at(g).y); });
  if (!all) out_ << animate("opacity", [](const SceneFrame& g) { return g.reference ? "1" : "0"; });
  out_ << "</circle>\n";
}

void SvgWriter::leg() {
  namespace c = detail::colors;
  ghost();
  const std::string spring =
      std::string("stroke=\"") + c::spring + "\" stroke-width=\"2\" stroke-dasharray=\"5 3\"";
  line(
      "spring", spring, [](const SceneFrame& f) { return f.cog; },
      [](const SceneFrame& f) { return f.foot; });
  const double w = 2 * detail::kBodyHalfWidth * map_.scale,
               h = 2 * detail::kBodyHalfHeight * map_.scale;
  const SceneFrame& f0 = scene_.frames.front();
  auto body_x = [&](const SceneFrame& f) { return x(f.hip.x - detail::kBodyHalfWidth); };
  auto body_y = [&](const SceneFrame& f) { return y(f.hip.y + detail::kBodyHalfHeight); };
  out_ << "<rect id=\"body\" x=\"" << body_x(f0) << "\" y=\"" << body_y(f0) << "\" width=\""
       << fixed(w, 2) << "\" height=\"" << fixed(h, 2) << "\" rx=\"4\" fill=\"" << c::body << "\">"
       << animate("x", body_x) << animate("y", body_y) << "</rect>\n";
  const std::string segment = std::string("stroke=\"") + c::leg + "\" stroke-width=\"" +
                              fixed(detail::kLegWidth, 1) + "\" stroke-linecap=\"round\"";
  line(
      "thigh", segment, [](const SceneFrame& f) { return f.hip; },
      [](const SceneFrame& f) { return f.knee; });
  line(
      "shank", segment, [](const SceneFrame& f) { return f.knee; },
      [](const SceneFrame& f) { return f.foot; });
  const std::string joint =
      std::string("fill=\"") + c::joint + "\" stroke=\"" + c::body + "\" stroke-width=\"1.5\"";
  circle("hip", detail::kJointRadius, joint, [](const SceneFrame& f) { return f.hip; });
  circle("knee", detail::kJointRadius, joint, [](const SceneFrame& f) { return f.knee; });
  circle("foot", detail::kJointRadius, std::string("fill=\"") + c::body + "\"",
         [](const SceneFrame& f) { return f.foot; });
  circle("cog", detail::kCogRadius,
         std::string("fill=\"") + c::cog + "\" stroke=\"" + c::joint + "\" stroke-width=\"1.5\"",
         [](const SceneFrame& f) { return f.cog; });
}

void SvgWriter::point_mass() {
  namespace c = detail::colors;
  ghost();
  line(
      "spring", std::string("stroke=\"") + c::leg + "\" stroke-width=\"3\"",
      [](const SceneFrame& f) { return f.cog; }, [](const SceneFrame& f) { return f.foot; });
  circle("foot", detail::kJointRadius, std::string("fill=\"") + c::body + "\"",
         [](const SceneFrame& f) { return f.foot; });
  circle("cog", detail::kMassRadius, std::string("fill=\"") + c::cog + "\"",
         [](const SceneFrame& f) { return f.cog; });
}

void SvgWriter::labels() {
  for (const SceneHop& hop : scene_.hops) {
    const double at_x = hop.t_touchdown ? hop.touchdown_foot.x : scene_.frames.back().cog.x;
    const std::string top = fixed(map_.margin + 14, 2);
    out_ << "<text id=\"hop-" << hop.number << "\" x=\"" << x(at_x) << "\" y=\"" << top
         << "\" text-anchor=\"middle\" fill=\""
         << (hop.summary.ok ? detail::colors::label : detail::colors::failure) << "\">"
         << appear_at(hop.t_start) << "<tspan x=\"" << x(at_x) << "\">"
         << escaped(detail::hop_title(hop)) << "</tspan><tspan x=\"" << x(at_x) << "\" dy=\"15\">"
         << escaped(detail::hop_detail(hop)) << "</tspan></text>\n";
  }
}

void SvgWriter::failure_mark() {
  const SceneFrame& last = scene_.frames.back();
  const double cx = map_.px(last.cog.x), cy = map_.py(last.cog.y), r = 10;
  out_ << "<g id=\"failure\" stroke=\"" << detail::colors::failure << "\" stroke-width=\"3\">"
       << appear_at(last.t) << "<line x1=\"" << fixed(cx - r, 2) << "\" y1=\"" << fixed(cy - r, 2)
       << "\" x2=\"" << fixed(cx + r, 2) << "\" y2=\"" << fixed(cy + r, 2) << "\"/><line x1=\""
       << fixed(cx - r, 2) << "\" y1=\"" << fixed(cy + r, 2) << "\" x2=\"" << fixed(cx + r, 2)
       << "\" y2=\"" << fixed(cy - r, 2) << "\"/><text x=\"" << fixed(cx, 2) << "\" y=\""
       << fixed(cy - 2 * r, 2) << "\" stroke=\"none\" fill=\"" << detail::colors::failure
       << "\" text-anchor=\"middle\">" << escaped(detail::failure_text(scene_)) << "</text></g>\n";
}

}  // namespace

std::string svg_animation(const RunScene& scene, const AnimationOptions& options) {
  validate(options);
  return SvgWriter(scene, options).build();
}

}  // namespace hoplab
