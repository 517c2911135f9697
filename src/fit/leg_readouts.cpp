// The paper's read-outs computed for a leg (leg_readouts.hpp): one computation per figure, run
// only when one of its targets is asked for.
#include "hoplab/fit/leg_readouts.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <optional>

#include "hoplab/analysis/return_map.hpp"
#include "hoplab/analysis/stable_speed.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/core/polyline_terrain.hpp"
#include "hoplab/core/quantity_rules.hpp"
#include "hoplab/fit/leg_targets.hpp"
#include "hoplab/leg/impact.hpp"
#include "hoplab/leg/inverse_kinematics.hpp"
#include "hoplab/model/trajectory.hpp"
#include "hoplab/plan/deadbeat.hpp"
#include "hoplab/sim/knee_torque.hpp"
#include "hoplab/sim/leg_sim.hpp"
#include "hoplab/slipic/slipic_model.hpp"

namespace hoplab {
namespace {

constexpr double kDeg = M_PI / 180;
using Values = std::map<std::string, Readout>;

LegParams with_knee(LegParams leg, Knee knee) {
  leg.knee = knee;
  return leg;
}

// SLIPic of the leg at the paper's conditions (k = 4000 N/m, l0- = 0.30 m, g = 9.81 m/s^2).
HybridModel slipic_of(const LegParams& leg) {
  SlipicParams p;
  p.leg = leg;
  return slipic_model(p);
}

double apex_speed_at(double E, double m, double g, double y) {
  return std::sqrt(2 * (E - m * g * y) / m);
}

void fail_all(Values& out, const std::vector<const char*>& names, const std::string& note) {
  for (const char* name : names) out[name] = {NAN, note};
}

// Fig. 2: the periodic hop of SLIPic from the apex 0.5 m at 2.5 m/s.
void fig2(const LegParams& leg, Values& out) {
  const std::vector<const char*> names = {
      "fig2_alpha",  "fig2_l0_plus",     "fig2_cog_min", "fig2_vy_before",       "fig2_vy_after",
      "fig2_vx_min", "fig2_touchdown_x", "fig2_apex_x",  "touchdown_inner_knee", "touchdown_loss"};
  const HybridModel model = slipic_of(leg);
  const std::unique_ptr<StepData> data = model.make_data();
  const FlatTerrain ground(0);
  const Apex apex{0.0, 0.5, 2.5};
  auto solutions = periodic_alpha(model, *data, apex, 1 * kDeg, 60 * kDeg, ground);
  if (solutions.empty())
    return fail_all(out, names, "no periodic alpha in 1..60 deg from the apex 0.5 m at 2.5 m/s");
  const double alpha = solutions.front().value;
  TrajectoryResult run = run_trajectory(
      model, *data, apex, [alpha](int, const Apex&) { return alpha; }, 1, ground, 1e-4);
  if (!run.ok) return fail_all(out, names, "the periodic hop failed: " + run.detail);
  const StepResult& step = run.steps.front();
  const auto& y = run.trace.column("y");
  const auto& vx = run.trace.column("vx");
  const ImpactLoss impact =
      impact_loss(leg, alpha, model.touchdown_length(), step.touchdown.vx, step.touchdown.vy);
  out["fig2_alpha"] = {alpha, ""};
  out["fig2_l0_plus"] = {step.l0_stance, ""};
  out["fig2_cog_min"] = {*std::min_element(y.begin(), y.end()), ""};
  out["fig2_vy_before"] = {step.touchdown.vy, ""};
  out["fig2_vy_after"] = {impact.v_plus.y(), ""};
  out["fig2_vx_min"] = {*std::min_element(vx.begin(), vx.end()), ""};
  out["fig2_touchdown_x"] = {step.touchdown.x, ""};
  out["fig2_apex_x"] = {step.apex.x, ""};
  const Posture posture = posture_at_cog(leg, alpha, model.touchdown_length(), Vec2(0, 0));
  out["touchdown_inner_knee"] = {posture.inner_knee, ""};
  out["touchdown_loss"] = {impact.fraction, ""};
}

// Fig. 3c: the largest stable apex speed of the backward knee at each energy.
void fig3c(const LegParams& leg, const ReadoutSetup& setup, Values& out) {
  const HybridModel model = slipic_of(with_knee(leg, Knee::backward));
  const std::unique_ptr<StepData> data = model.make_data();
  const FlatTerrain ground(0);
  for (int E : {25, 35, 50}) {
    StableSpeedSpec spec;
    spec.E = E;
    spec.alpha_min = setup.fig3c_alpha_min;
    spec.alpha_max = setup.fig3c_alpha_max;
    spec.n_alpha = setup.fig3c_n_alpha;
    spec.y_min = 0.2;
    spec.y_max = 1.0;
    spec.n_heights = setup.fig3c_n_heights;
    const StableSpeed s = largest_stable_speed(model, *data, spec, ground);
    const std::string name = "fig3c_speed_" + std::to_string(E);
    if (!s.found)
      out[name] = {NAN, "no stable fixed point"};
    else
      out[name] = {s.point.vx, s.at_edge ? "at the edge of the alpha range" : ""};
  }
}

const std::vector<TerrainStep>& fig4_steps() {
  static const std::vector<TerrainStep> steps = {{0, 0},       {1.25, -0.08}, {2.65, 0.08},
                                                 {3.65, 0.02}, {4.85, 0.05},  {6.35, -0.08}};
  return steps;
}

// True when the first four hops of Fig. 4 (dead-beat alpha, apex held at 0.5 m) succeed with
// the energy step dE at the fourth.
bool fig4_step_fits(const LegParams& leg, double dE) {
  const auto model = std::make_shared<const HybridModel>(slipic_of(leg));
  const std::unique_ptr<StepData> data = model->make_data();
  const PolylineTerrain terrain = step_terrain(fig4_steps());
  PlannerOptions options;
  options.alpha_min = 0.5 * kDeg;
  options.alpha_max = 45 * kDeg;
  DeadbeatPlanner planner(model, options);
  std::vector<CommandEntry> entries(2);
  entries[0].hop = 1;
  entries[0].y = 0.5;
  entries[0].vx = 2.5;
  entries[1].hop = 4;
  entries[1].dE = dE;
  const CommandSequence commands(entries);
  try {
    TrajectoryResult run =
        run_trajectory(*model, *data, {0.0, 0.5, 2.5},
                       planned_command_law(planner, commands, terrain), 4, terrain, 0.05);
    return run.ok;
  } catch (const InputError&) {  // the planner found no alpha, or the leg cannot store dE
    return false;
  }
}

// Fig. 4: the largest energy step the fourth stance can take.
void fig4(const LegParams& leg, Values& out) {
  constexpr double kMost = 30;
  if (!fig4_step_fits(leg, 0)) {
    out["fig4_energy_step"] = {NAN, "the first four hops of Fig. 4 fail without an energy step"};
    return;
  }
  if (fig4_step_fits(leg, kMost)) {
    out["fig4_energy_step"] = {kMost, "at least 30 J (the bisection's top)"};
    return;
  }
  double lo = 0, hi = kMost;
  while (hi - lo > 1e-3) {
    const double mid = 0.5 * (lo + hi);
    (fig4_step_fits(leg, mid) ? lo : hi) = mid;
  }
  out["fig4_energy_step"] = {lo, ""};
}

// One hop of the ODE leg from the apex at height y on energy E, every step recorded.
LegSimResult one_hop(const LegSimParams& params, double E, double y, double alpha) {
  LegSim sim(params);
  const double m = params.leg.total_mass();
  return sim.run({0.0, y, apex_speed_at(E, m, params.g, y)}, alpha, 1, FlatTerrain(0));
}

// Fig. 5a: the knee torque of the ODE leg at 50 J.
void fig5a(const LegParams& leg, const ReadoutSetup& setup, Values& out) {
  const std::vector<const char*> names = {"fig5_peak_torque", "fig5_flexion", "fig5_extension",
                                          "fig5_hysteresis"};
  LegSimParams params;
  params.leg = leg;
  params.dt = setup.sim_dt;
  params.trace_dt = 0;
  LegSimResult run = one_hop(params, 50, 0.7, 10 * kDeg);
  if (!run.ok) return fail_all(out, names, "the 50 J hop of the ODE leg failed: " + run.detail);
  const auto &phase = run.trace.column("phase"), &tau = run.trace.column("tau_knee");
  const auto& deflection = run.trace.column("knee_deflection");
  // Flexion bends the knee further: phi_knee away from 0, negative for the forward knee.
  const double bend = leg.knee == Knee::forward ? -1.0 : 1.0;
  double peak = 0, flexion = -INFINITY, extension = -INFINITY;
  for (std::size_t i = 0; i < phase.size(); ++i) {
    if (phase[i] != 1) continue;
    peak = std::max(peak, std::abs(tau[i]));
    flexion = std::max(flexion, bend * deflection[i]);
    extension = std::max(extension, -bend * deflection[i]);
  }
  out["fig5_peak_torque"] = {peak, ""};
  out["fig5_flexion"] = {flexion, ""};
  out["fig5_extension"] = {extension, ""};
  out["fig5_hysteresis"] = {knee_torque_curve(run.trace, 1).hysteresis, ""};
}

// Fig. 5b: the knee stiffness under the rectified spring, mean over 25, 30 and 40 J.
void fig5b(const LegParams& leg, const ReadoutSetup& setup, Values& out) {
  LegSimParams params;
  params.leg = leg;
  params.dt = setup.sim_dt;
  params.trace_dt = 0;
  params.spring.kind = SpringKind::rectified;
  params.spring.s_seg = 0.5 * (leg.thigh.length + leg.shank.length);
  double sum = 0;
  for (int E : {25, 30, 40}) {
    LegSimResult run = one_hop(params, E, 0.45, 8 * kDeg);
    if (!run.ok) {
      out["fig5b_stiffness"] = {NAN, "the rectified " + std::to_string(E) +
                                         " J hop of the ODE leg failed: " + run.detail};
      return;
    }
    sum -= knee_torque_curve(run.trace, 1).stiffness;  // resisting the deflection: positive
  }
  out["fig5b_stiffness"] = {sum / 3, ""};
}

// Which computation makes a target.
enum class Figure { fig2, fig3c, fig4, fig5a, fig5b };

Figure figure_of(const std::string& name) {
  paper_target(name);  // InputError for an unknown name
  if (name.rfind("fig3c_", 0) == 0) return Figure::fig3c;
  if (name.rfind("fig4_", 0) == 0) return Figure::fig4;
  if (name.rfind("fig5b_", 0) == 0) return Figure::fig5b;
  if (name.rfind("fig5_", 0) == 0) return Figure::fig5a;
  return Figure::fig2;
}

void compute(Figure f, const LegParams& leg, const ReadoutSetup& setup, Values& out) {
  switch (f) {
    case Figure::fig2:
      return fig2(leg, out);
    case Figure::fig3c:
      return fig3c(leg, setup, out);
    case Figure::fig4:
      return fig4(leg, out);
    case Figure::fig5a:
      return fig5a(leg, setup, out);
    case Figure::fig5b:
      return fig5b(leg, setup, out);
  }
}

}  // namespace

void validate(const ReadoutSetup& s) {
  auto alpha = [](const char* name, double a) { rules::angle_of_attack().check(name, a); };
  alpha("fig3c_alpha_min", s.fig3c_alpha_min);
  alpha("fig3c_alpha_max", s.fig3c_alpha_max);
  if (!(s.fig3c_alpha_min < s.fig3c_alpha_max))
    throw InputError("fig3c_alpha_max", "> fig3c_alpha_min", format_number(s.fig3c_alpha_max));
  if (s.fig3c_n_alpha < 2 || s.fig3c_n_alpha > 1000)
    throw InputError("fig3c_n_alpha", "in [2, 1000]", std::to_string(s.fig3c_n_alpha));
  if (s.fig3c_n_heights < 10 || s.fig3c_n_heights > 10000)
    throw InputError("fig3c_n_heights", "in [10, 10000]", std::to_string(s.fig3c_n_heights));
  if (!(s.sim_dt > 0 && s.sim_dt <= 1e-3))
    throw InputError("sim_dt", "in (0, 1e-3]", format_number(s.sim_dt));
}

std::vector<Readout> leg_readouts(const LegParams& leg, const std::vector<std::string>& names,
                                  const ReadoutSetup& setup) {
  validate(setup);
  validate(leg);
  std::vector<Figure> figures;
  for (const std::string& name : names) {
    const Figure f = figure_of(name);
    if (std::find(figures.begin(), figures.end(), f) == figures.end()) figures.push_back(f);
  }
  const LegParams knee_leg = with_knee(leg, setup.knee);
  Values values;
  for (Figure f : figures) {
    try {
      compute(f, knee_leg, setup, values);
    } catch (const InputError& e) {  // a leg the figure cannot use (l0 beyond its reach, ...)
      for (const LegTarget& t : paper_targets())
        if (figure_of(t.name) == f) values[t.name] = {NAN, e.what()};
    }
  }
  std::vector<Readout> out;
  for (const std::string& name : names) out.push_back(values.at(name));
  return out;
}

}  // namespace hoplab
