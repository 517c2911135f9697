// A RunScene from a run's trace: the body's points at every row (the leg's kinematics for an
// articulated leg), the hops, the display frames and the box that holds the drawing.
#include "hoplab/view/run_scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hoplab/core/errors.hpp"
#include "hoplab/leg/kinematics.hpp"
#include "scene_detail.hpp"

namespace hoplab {
namespace {

// The columns a scene reads; optional ones are null when the trace lacks them.
struct RunColumns {
  const std::vector<double>* t = nullptr;
  const std::vector<double>* phase = nullptr;
  const std::vector<double>* hop = nullptr;
  const std::vector<double>* vy = nullptr;
  const std::vector<double>* q[4] = {};        // x_body, y_body, phi_hip, phi_knee (leg)
  const std::vector<double>* cog_x = nullptr;  // x for a point mass
  const std::vector<double>* cog_y = nullptr;
  const std::vector<double>* foot_x = nullptr;
  const std::vector<double>* foot_y = nullptr;
  const std::vector<double>* ref_x = nullptr;
  const std::vector<double>* ref_y = nullptr;
};

BodyKind detect_body(const Trace& trace) {
  if (trace.find("phi_hip") && trace.find("phi_knee")) return BodyKind::articulated_leg;
  if (trace.find("x") && trace.find("y") && trace.find("foot_x")) return BodyKind::point_mass;
  throw InputError("run.trace",
                   "the trace of a run (an articulated leg's x_body, y_body, phi_hip, phi_knee, "
                   "cog_x, cog_y, phase, or a point mass's t, x, y, phase, foot_x, foot_y)",
                   "columns " + detail::join(trace.names()));
}

RunColumns read_columns(const Trace& trace, BodyKind body) {
  auto required = [&](const char* name) -> const std::vector<double>* {
    if (auto index = trace.find(name)) return &trace.column(*index);
    throw InputError(
        "run.trace",
        std::string("a ") + body_kind_name(body) + " trace with a column \"" + name + "\"",
        "columns " + detail::join(trace.names()));
  };
  auto optional = [&](const char* name) -> const std::vector<double>* {
    auto index = trace.find(name);
    return index ? &trace.column(*index) : nullptr;
  };
  RunColumns c;
  c.t = required("t");
  c.phase = required("phase");
  c.hop = optional("hop");
  c.vy = optional(body == BodyKind::articulated_leg ? "cog_vy" : "vy");
  if (body == BodyKind::articulated_leg) {
    const char* q_names[4] = {"x_body", "y_body", "phi_hip", "phi_knee"};
    for (int i = 0; i < 4; ++i) c.q[i] = required(q_names[i]);
    c.cog_x = required("cog_x");
    c.cog_y = required("cog_y");
  } else {
    c.cog_x = required("x");
    c.cog_y = required("y");
    c.foot_x = required("foot_x");
    c.foot_y = required("foot_y");
  }
  c.ref_x = optional("cog_ref_x");
  c.ref_y = optional("cog_ref_y");
  return c;
}

bool finite(const ViewPoint& p) {
  return std::isfinite(p.x) && std::isfinite(p.y);
}

// Every row's points; rows whose body points are not finite (a diverged run) are dropped.
std::vector<SceneFrame> row_points(const RunColumns& c, BodyKind body, const LegParams* leg) {
  const std::size_t rows = c.t->size();
  std::vector<SceneFrame> points;
  points.reserve(rows);
  for (std::size_t i = 0; i < rows; ++i) {
    SceneFrame f;
    f.row = i;
    f.t = (*c.t)[i];
    f.stance = (*c.phase)[i] >= 0.5;
    f.cog = {(*c.cog_x)[i], (*c.cog_y)[i]};
    if (body == BodyKind::articulated_leg) {
      const Vec4 q((*c.q[0])[i], (*c.q[1])[i], (*c.q[2])[i], (*c.q[3])[i]);
      const Vec2 knee = knee_position(*leg, q), foot = foot_position(*leg, q);
      f.hip = {q[0], q[1]};
      f.knee = {knee.x(), knee.y()};
      f.foot = {foot.x(), foot.y()};
    } else {
      f.foot = {(*c.foot_x)[i], (*c.foot_y)[i]};
      f.hip = f.knee = f.cog;
    }
    if (c.ref_x && c.ref_y) {
      const ViewPoint ref{(*c.ref_x)[i], (*c.ref_y)[i]};
      if (finite(ref)) f.reference = ref;
    }
    if (std::isfinite(f.t) && finite(f.cog) && finite(f.foot) && finite(f.hip) && finite(f.knee))
      points.push_back(f);
  }
  return points;
}

// Hop numbers: the trace's hop column, or counted at each apex (vy turning negative in the
// flight after a stance; without vy, at the lift-off). The last row ends the last hop.
void number_hops(std::vector<SceneFrame>& points, const RunColumns& c) {
  int hop = 1;
  bool had_stance = false;
  for (SceneFrame& f : points) {
    if (c.hop) {
      f.hop = static_cast<int>(std::lround((*c.hop)[f.row]));
      continue;
    }
    const bool last = &f == &points.back();
    if (f.stance) {
      had_stance = true;
    } else if (had_stance && !last && (!c.vy || (*c.vy)[f.row] <= 1e-9)) {
      ++hop;
      had_stance = false;
    }
    f.hop = hop;
  }
}

std::vector<SceneHop> scene_hops(const std::vector<SceneFrame>& points,
                                 const std::vector<HopSummary>& summaries) {
  std::vector<SceneHop> hops;
  for (const SceneFrame& f : points) {
    if (hops.empty() || f.hop != hops.back().number) {
      SceneHop hop;
      hop.number = f.hop;
      hop.t_start = f.t;
      if (f.hop >= 1 && static_cast<std::size_t>(f.hop) <= summaries.size())
        hop.summary = summaries[static_cast<std::size_t>(f.hop) - 1];
      hops.push_back(hop);
    }
    if (f.stance && !hops.back().t_touchdown) {
      hops.back().t_touchdown = f.t;
      hops.back().touchdown_foot = f.foot;
    }
  }
  return hops;
}

// Frames: rows at least `interval` apart, with the first, the last and both sides of every
// phase change and the first row of every hop (where the viewer's hop buttons go); of rows at
// one instant (SLIPic's pre- and post-impact rows) the later one.
std::vector<SceneFrame> select_frames(const std::vector<SceneFrame>& points, double interval) {
  std::vector<SceneFrame> frames;
  double last = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const bool event = i == 0 || i + 1 == points.size() ||
                       points[i].stance != points[i - 1].stance ||
                       points[i].stance != points[i + 1].stance ||
                       points[i].hop != points[i - 1].hop;  // a hop's first row: its start
    if (!event && points[i].t - last < interval * (1 - 1e-9)) continue;
    if (!frames.empty() && points[i].t - frames.back().t < 1e-9)
      frames.back() = points[i];
    else
      frames.push_back(points[i]);
    last = points[i].t;
  }
  return frames;
}

constexpr double kHoleDepth = 0.5;  // m

void fit_box(RunScene& scene, const std::vector<SceneFrame>& points) {
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  auto cover = [&](const ViewPoint& p) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  };
  for (const SceneFrame& f : points) {
    for (const ViewPoint& p : {f.cog, f.foot, f.hip, f.knee}) cover(p);
    if (f.reference) cover(*f.reference);
  }
  // The ground in view, down to kHoleDepth below the lowest point of the run: a deeper floor
  // (a gap's, 2 m down) runs out of the frame, so the gap shows as a hole.
  const double lowest = y0 - kHoleDepth;
  const double ground_lo = detail::ground_height(scene.terrain, x0);
  const double ground_hi = detail::ground_height(scene.terrain, x1);
  y0 = std::min(y0, std::max(lowest, std::min(ground_lo, ground_hi)));
  for (const ViewPoint& v : scene.terrain)
    if (v.x >= x0 && v.x <= x1 && v.y >= lowest) y0 = std::min(y0, v.y);
  scene.x_min = x0 - 0.15;
  scene.x_max = x1 + 0.15;
  scene.y_min = y0 - 0.05;
  scene.y_max = y1 + 0.15;  // room for the hop labels
}

}  // namespace

const char* body_kind_name(BodyKind kind) {
  return kind == BodyKind::articulated_leg ? "leg" : "point_mass";
}

std::pair<double, double> run_x_range(const Trace& trace) {
  double lo = INFINITY, hi = -INFINITY;
  for (const char* name : {"x", "cog_x", "x_body", "foot_x", "cog_ref_x"})
    if (auto index = trace.find(name))
      for (double v : trace.column(*index))
        if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!(lo <= hi)) return {0.0, 1.0};
  return {lo - 0.5, hi + 0.5};
}

RunScene build_run_scene(const RunInput& input, const SceneOptions& options) {
  if (!input.trace) throw InputError("run.trace", "a trace", "none");
  const Trace& trace = *input.trace;
  if (trace.row_count() == 0)
    throw InputError("run.trace", "a trace with at least one row", "0 rows");
  if (!(options.frame_interval >= 0) || !std::isfinite(options.frame_interval))
    throw InputError("frame_interval", ">= 0", format_number(options.frame_interval));
  RunScene scene;
  scene.body = detect_body(trace);
  const RunColumns columns = read_columns(trace, scene.body);
  detail::require_time_order(*columns.t);
  std::optional<LegParams> leg;
  if (scene.body == BodyKind::articulated_leg)
    leg = input.leg ? *input.leg : detail::leg_from_metadata(trace.metadata());
  std::vector<SceneFrame> points = row_points(columns, scene.body, leg ? &*leg : nullptr);
  if (points.empty())
    throw InputError("run.trace", "a trace with a row of finite positions", "none finite");
  number_hops(points, columns);
  scene.hops = scene_hops(points, input.hops);
  scene.terrain = detail::checked_terrain(input.terrain, points);
  fit_box(scene, points);
  scene.frames = select_frames(points, options.frame_interval);
  scene.plots = detail::linked_plots(trace, scene.frames, options.max_plot_points);
  scene.ok = input.ok;
  scene.failure = input.failure;
  scene.reason = input.reason;
  scene.title = input.title;
  return scene;
}

}  // namespace hoplab
