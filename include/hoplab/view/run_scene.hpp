#pragma once
// What an animation of a run draws, computed once from plain data: the trace of the run, its
// hops (labels), the leg's parameters (for an articulated leg) and the ground profile. The
// writers (animation.hpp: SVG, HTML viewer, GIF) and the map viewer only lay this out.
//
// Two kinds of trace are understood, told apart by their columns:
// - an articulated leg (sim:run, LegSim): q = x_body, y_body, phi_hip, phi_knee, with cog_x,
//   cog_y, phase and optionally hop, foot_x, foot_y, cog_ref_x, cog_ref_y (the SLIPic ghost).
//   The hip, knee and foot are computed from q with the leg's kinematics (leg/kinematics.hpp).
// - a point mass on a spring (m:trajectory of SLIP or SLIPic): t, x, y, vy, phase, foot_x,
//   foot_y; hops are counted at each apex (vy turning negative after a stance).
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hoplab/core/trace.hpp"
#include "hoplab/leg/params.hpp"

namespace hoplab {

struct ViewPoint {
  double x = 0.0, y = 0.0;  // m
};

// One hop of the run's hops list (NaN where the list does not say).
struct HopSummary {
  double alpha = NAN;                                // rad, the commanded angle of attack
  double dE = NAN;                                   // J, the commanded energy change
  double apex_x = NAN, apex_y = NAN, apex_vx = NAN;  // the apex that ends the hop
  bool ok = true;
  std::string failure;  // failure name when the hop failed ("fall", ...)
};

struct RunInput {
  const Trace* trace = nullptr;
  std::vector<HopSummary> hops;
  // The leg of an articulated-leg trace; when unset, read from the trace metadata
  // ("model": {"leg": {...}}, as LegSim writes it).
  std::optional<LegParams> leg;
  // Ground vertices in non-decreasing x (two at one x make a riser), covering the run; empty:
  // flat ground at 0 (terrain_profile.hpp samples a Terrain).
  std::vector<ViewPoint> terrain;
  bool ok = true;  // false: the run failed; it is drawn up to the failure and marked
  std::string failure, reason;
  std::string title;
};

enum class BodyKind { articulated_leg, point_mass };
const char* body_kind_name(BodyKind kind);  // "leg", "point_mass"

// One drawn instant: a row of the trace.
struct SceneFrame {
  std::size_t row = 0;
  double t = 0.0;  // s
  int hop = 1;     // counted from 1
  bool stance = false;
  ViewPoint cog, foot;
  ViewPoint hip, knee;                 // articulated leg only
  std::optional<ViewPoint> reference;  // the SLIPic CoG of the same hop (the ghost)
};

struct SceneHop {
  int number = 1;
  double t_start = 0.0;  // s, the apex the hop starts from (the run's first row for hop 1)
  std::optional<double> t_touchdown;  // s, its first stance row
  ViewPoint touchdown_foot;           // the foot at touchdown (labels are drawn above it)
  HopSummary summary;
};

// A plot linked to the animation: curves against time (the cursor is a vertical line at the
// current time) or one column against another (the cursor is a dot at the current frame).
struct ScenePlot {
  struct Curve {
    std::string name;
    std::vector<double> y;  // display units, NaN breaks the line
  };
  std::string title, x_label, y_label;
  bool against_time = true;
  std::vector<double> x;  // display units
  std::vector<Curve> curves;
  std::vector<double> cursor_x, cursor_y;  // per frame (not against time); NaN: no dot
};

struct RunScene {
  BodyKind body = BodyKind::point_mass;
  std::vector<SceneFrame> frames;  // in time order; a subset of the rows (display only)
  std::vector<SceneHop> hops;
  std::vector<ViewPoint> terrain;
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;  // m, the box everything drawn fits in
  std::vector<ScenePlot> plots;
  bool ok = true;
  std::string failure, reason, title;
  double t_begin() const { return frames.front().t; }
  double t_end() const { return frames.back().t; }
};

struct SceneOptions {
  // Frames are trace rows at least this far apart in run time (s); the first and last rows and
  // every phase change (touchdown, lift-off) and each hop's first row are always frames. 0 keeps
  // every row.
  double frame_interval = 1.0 / 240;
  std::size_t max_plot_points = 2000;  // plot rows, taken at an even stride (events kept)
};

// Builds the scene. InputError names the parameter ("run.trace", "leg", "terrain") for a trace
// without rows or without the columns of either kind, a leg trace without leg parameters, a
// ground profile the foot does not stand on in stance (the run's terrain was not given), or
// non-finite positions.
RunScene build_run_scene(const RunInput& input, const SceneOptions& options = {});

// The x range (m) a run's drawing covers (CoG, foot and hip columns), for sampling its terrain.
std::pair<double, double> run_x_range(const Trace& trace);

}  // namespace hoplab
