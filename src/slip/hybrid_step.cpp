#include "hoplab/slip/hybrid_step.hpp"

#include <cmath>
#include <optional>
#include <vector>

#include "hoplab/core/errors.hpp"
#include "hoplab/slip/flight.hpp"

namespace hoplab {
namespace {
// Writes trajectory rows: flight and stance states, and the grid of sample times t_offset + j dt.
class RowWriter {
 public:
  RowWriter(StepRecorder* recorder, double m, double g, double l0, double alpha)
      : recorder_(recorder),
        m_(m),
        g_(g),
        l0_(l0),
        sin_a_(std::sin(alpha)),
        cos_a_(std::cos(alpha)) {
    if (recorder_) next_j_ = static_cast<long>(std::floor(recorder_->t_offset / recorder_->dt)) + 1;
  }
  bool active() const { return recorder_ != nullptr; }

  // Step-local time of the next grid sample.
  double next_sample() const { return next_j_ * recorder_->dt - recorder_->t_offset; }
  // Moves the grid past step-local time t.
  void skip_to(double t) {
    while (next_sample() <= t) ++next_j_;
  }

  void flight(double t, double x, double y, double vx, double vy) {
    double foot_x = x + l0_ * sin_a_, foot_y = y - l0_ * cos_a_;
    push(t, x, y, vx, vy, 0, foot_x, foot_y, l0_, 0.0, 0.0);
  }
  void stance(double t, double x, double y, double vx, double vy, double foot_x, double foot_y,
              const LegSpring& spring) {
    double l = std::hypot(x - foot_x, y - foot_y);
    push(t, x, y, vx, vy, 1, foot_x, foot_y, l, spring.force(l), spring.energy(l));
  }
  // Grid samples of a ballistic arc from (t0, state) strictly before t_end (minus a margin).
  void ballistic(double t0, double x0, double y0, double vx, double vy0, double t_end) {
    for (double t = next_sample(); t < t_end - event_margin; t = next_sample()) {
      double tau = t - t0;
      flight(t, x0 + vx * tau, y0 + vy0 * tau - 0.5 * g_ * tau * tau, vx, vy0 - g_ * tau);
      ++next_j_;
    }
  }

  static constexpr double event_margin = 1e-9;  // s; grid samples this close to an event drop

 private:
  void push(double t, double x, double y, double vx, double vy, double phase, double foot_x,
            double foot_y, double l, double force, double e_spring) {
    double e_kin = 0.5 * m_ * (vx * vx + vy * vy), e_pot = m_ * g_ * y;
    recorder_->trace->push({recorder_->t_offset + t, x, y, vx, vy, phase, foot_x, foot_y, l, force,
                            e_kin, e_pot, e_spring, e_kin + e_pot + e_spring});
  }

  StepRecorder* recorder_;
  double m_, g_, l0_, sin_a_, cos_a_;
  long next_j_ = 0;
};

Failure failure_of(StanceEnd end) {
  switch (end) {
    case StanceEnd::liftoff:
      return Failure::none;
    case StanceEnd::fall:
      return Failure::fall;
    case StanceEnd::reversal:
      return Failure::reversal;
    case StanceEnd::horizon:
      return Failure::no_liftoff;
    case StanceEnd::diverged:
      return Failure::diverged;
  }
  return Failure::diverged;
}

}  // namespace

HybridSystem hybrid_system(const SlipParams& params) {
  const StanceSettings& s = params.stance;
  return {params.m, params.g, params.l0, s.rtol.value_or(default_rtol(s.integrator)),
          s.atol.value_or(default_atol(s.integrator))};
}

std::vector<std::string> hybrid_trajectory_columns() {
  return {"t",      "x", "y",     "vx",    "vy",    "phase",    "foot_x",
          "foot_y", "l", "F_leg", "E_kin", "E_pot", "E_spring", "E_total"};
}

void check_step_input(const Apex& start, const StepCommand& command) {
  require_finite("x", start.x);
  require_finite("y", start.y);
  require_nonnegative("vx", start.vx);
  require_finite("alpha", command.alpha);
  if (!(std::abs(command.alpha) < M_PI / 2))
    throw InputError("alpha", "in (-pi/2, pi/2)", format_number(command.alpha));
  if (command.k) require_positive("k", *command.k);
}

StepResult hybrid_step(const HybridSystem& system, StanceIntegrator& stance, const Apex& start,
                       const StepCommand& command, double k, const Terrain& terrain,
                       StepRecorder* recorder, const TouchdownReset& reset) {
  const double m = system.m, g = system.g, alpha = command.alpha;
  StepResult result;
  auto fail = [&](Failure failure) {
    result.ok = false;
    result.failure = failure;
    result.detail = failure_text(failure);
    return result;
  };

  // Descending flight (closed form) to touchdown, then the model's reset.
  TouchdownOutcome td = flight_to_touchdown(start, alpha, system.l0, g, terrain, flight_horizon);
  std::optional<StanceStart> after;
  if (td.failure == Failure::none) after = reset.reset(td.state, command, k);

  RowWriter rows(recorder, m, g, system.l0, alpha);
  if (rows.active() && recorder->include_start) rows.flight(0.0, start.x, start.y, start.vx, 0.0);
  if (rows.active()) rows.skip_to(0.0);
  if (td.failure != Failure::none) return fail(td.failure);

  result.touchdown = td.state;
  const EventState& s0 = td.state;
  const LegSpring& spring = after->spring;
  result.dl = after->dl;
  result.loss = after->loss;
  result.l0_stance = spring.rest_length();
  if (rows.active()) {
    rows.ballistic(0.0, start.x, start.y, start.vx, 0.0, s0.t);
    bool impact = after->vx != s0.vx || after->vy != s0.vy || spring.rest_length() != system.l0;
    if (impact) rows.flight(s0.t, s0.x, s0.y, s0.vx, s0.vy);
    rows.stance(s0.t, s0.x, s0.y, after->vx, after->vy, s0.foot_x, s0.foot_y, spring);
    rows.skip_to(s0.t);
  }

  // Stance (eq. 1) in foot-relative coordinates.
  StanceProblem problem;
  problem.m = m;
  problem.g = g;
  problem.spring = spring;
  problem.start = {s0.x - s0.foot_x, s0.y - s0.foot_y, after->vx, after->vy};
  problem.horizon = 20 * M_PI / std::sqrt(spring.stiffness_at_rest() / m);
  problem.rtol = system.rtol;
  problem.atol = system.atol;
  std::vector<std::pair<double, StanceState>> samples;
  StanceSampling sampling;
  if (rows.active()) {
    sampling.first = rows.next_sample() - s0.t;
    sampling.dt = recorder->dt;
    sampling.emit = [&](double t, const StanceState& s) { samples.emplace_back(t, s); };
  }
  StanceOutcome outcome = stance.integrate(problem, rows.active() ? &sampling : nullptr);

  EventState& lo = result.liftoff;
  lo.t = s0.t + outcome.t;
  lo.foot_x = s0.foot_x;
  lo.foot_y = s0.foot_y;
  lo.x = s0.foot_x + outcome.state[0];
  lo.y = s0.foot_y + outcome.state[1];
  lo.vx = outcome.state[2];
  lo.vy = outcome.state[3];
  result.stance_time = outcome.t;
  if (rows.active()) {
    for (const auto& [t, s] : samples) {
      if (t >= outcome.t - RowWriter::event_margin) break;
      rows.stance(s0.t + t, s0.foot_x + s[0], s0.foot_y + s[1], s[2], s[3], s0.foot_x, s0.foot_y,
                  spring);
    }
    rows.stance(lo.t, lo.x, lo.y, lo.vx, lo.vy, lo.foot_x, lo.foot_y, spring);
    rows.skip_to(lo.t);
  }
  if (Failure failure = failure_of(outcome.end); failure != Failure::none) return fail(failure);

  // Ascending flight (closed form) to the next apex.
  ApexOutcome apex = flight_to_apex(lo, g);
  if (apex.failure != Failure::none) return fail(apex.failure);
  result.ok = true;
  result.apex = apex.apex;
  result.flight_time = s0.t + apex.rise_time;
  if (rows.active()) {
    double t_apex = result.flight_time + result.stance_time;  // as the trajectory adds it up
    rows.ballistic(lo.t, lo.x, lo.y, lo.vx, lo.vy, t_apex);
    rows.flight(t_apex, apex.apex.x, apex.apex.y, apex.apex.vx, 0.0);
  }
  return result;
}

}  // namespace hoplab
