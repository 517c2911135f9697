#include "hoplab/slip/slip_model.hpp"

#include <cmath>
#include <vector>

#include "hoplab/core/errors.hpp"
#include "hoplab/slip/flight.hpp"

namespace hoplab {
namespace {
constexpr const char* fn = "slip:step";

void check_input(const Apex& start, const StepCommand& command) {
  require_finite(fn, "x", start.x);
  require_finite(fn, "y", start.y);
  require_nonnegative(fn, "vx", start.vx);
  require_finite(fn, "alpha", command.alpha);
  if (!(std::abs(command.alpha) < M_PI / 2))
    throw InputError(fn, "alpha", "in (-pi/2, pi/2)", format_number(command.alpha));
  if (command.k) require_positive(fn, "k", *command.k);
  if (command.dE != 0)
    throw InputError(fn, "dE", "0 (plain SLIP has no pre-compression)", format_number(command.dE));
}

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

const char* detail_of(Failure failure) {
  switch (failure) {
    case Failure::fall:
      return "the CoG reached the contact height during stance";
    case Failure::reversal:
      return "the forward speed turned negative during stance";
    case Failure::no_liftoff:
      return "the leg did not return to rest length within the stance horizon";
    case Failure::diverged:
      return "the stance integration diverged";
    case Failure::apex_below_touchdown:
      return "the apex is too low to place the leg at alpha";
    case Failure::no_touchdown:
      return "the foot did not meet the terrain within the flight horizon";
    case Failure::no_apex:
      return "lift-off with a downward velocity: there is no next apex";
    case Failure::none:
      break;
  }
  return "";
}
}  // namespace

SlipModel::SlipModel(const SlipParams& params) : params_(params) {
  validate(params_);
  stiffness_ = model_stiffness(params_);
  rtol_ = params_.rtol.value_or(default_rtol(params_.integrator));
  atol_ = params_.atol.value_or(default_atol(params_.integrator));
  stance_ = make_stance_integrator(params_.integrator);
}

SlipModel::SlipModel(const SlipModel& other)
    : params_(other.params_),
      stiffness_(other.stiffness_),
      rtol_(other.rtol_),
      atol_(other.atol_),
      stance_(other.stance_->clone()) {}

std::unique_ptr<StepModel> SlipModel::clone() const {
  return std::make_unique<SlipModel>(*this);
}

std::vector<std::string> SlipModel::trajectory_columns() const {
  return {"t",      "x", "y",     "vx",    "vy",    "phase",    "foot_x",
          "foot_y", "l", "F_leg", "E_kin", "E_pot", "E_spring", "E_total"};
}

StepResult SlipModel::step(const Apex& start, const StepCommand& command, const Terrain& terrain,
                           StepRecorder* recorder) {
  check_input(start, command);
  const double m = params_.m, g = params_.g, l0 = params_.l0;
  RowWriter rows(recorder, m, g, l0, command.alpha);
  if (rows.active() && recorder->include_start) rows.flight(0.0, start.x, start.y, start.vx, 0.0);
  if (rows.active()) rows.skip_to(0.0);

  StepResult result;
  auto fail = [&](Failure failure) {
    result.ok = false;
    result.failure = failure;
    result.detail = detail_of(failure);
    return result;
  };

  // Descending flight (closed form) to touchdown; the reset is the identity.
  TouchdownOutcome td = flight_to_touchdown(start, command.alpha, l0, g, terrain, flight_horizon);
  if (td.failure != Failure::none) return fail(td.failure);
  result.touchdown = td.state;
  const EventState& s0 = td.state;
  LegSpring spring = make_spring(params_, command.k.value_or(stiffness_));
  if (rows.active()) {
    rows.ballistic(0.0, start.x, start.y, start.vx, 0.0, s0.t);
    rows.stance(s0.t, s0.x, s0.y, s0.vx, s0.vy, s0.foot_x, s0.foot_y, spring);
    rows.skip_to(s0.t);
  }

  // Stance (eq. 1) in foot-relative coordinates.
  StanceProblem problem;
  problem.m = m;
  problem.g = g;
  problem.spring = spring;
  problem.start = {s0.x - s0.foot_x, s0.y - s0.foot_y, s0.vx, s0.vy};
  problem.horizon = 20 * M_PI / std::sqrt(spring.stiffness_at_rest() / m);
  problem.rtol = rtol_;
  problem.atol = atol_;
  std::vector<std::pair<double, StanceState>> samples;
  StanceSampling sampling;
  if (rows.active()) {
    sampling.first = rows.next_sample() - s0.t;
    sampling.dt = recorder->dt;
    sampling.emit = [&](double t, const StanceState& s) { samples.emplace_back(t, s); };
  }
  StanceOutcome stance = stance_->integrate(problem, rows.active() ? &sampling : nullptr);

  EventState& lo = result.liftoff;
  lo.t = s0.t + stance.t;
  lo.foot_x = s0.foot_x;
  lo.foot_y = s0.foot_y;
  lo.x = s0.foot_x + stance.state[0];
  lo.y = s0.foot_y + stance.state[1];
  lo.vx = stance.state[2];
  lo.vy = stance.state[3];
  result.stance_time = stance.t;
  if (rows.active()) {
    for (const auto& [t, s] : samples) {
      if (t >= stance.t - RowWriter::event_margin) break;
      rows.stance(s0.t + t, s0.foot_x + s[0], s0.foot_y + s[1], s[2], s[3], s0.foot_x, s0.foot_y,
                  spring);
    }
    rows.stance(lo.t, lo.x, lo.y, lo.vx, lo.vy, lo.foot_x, lo.foot_y, spring);
    rows.skip_to(lo.t);
  }
  if (Failure failure = failure_of(stance.end); failure != Failure::none) return fail(failure);

  // Ascending flight (closed form) to the next apex.
  ApexOutcome apex = flight_to_apex(lo, g);
  if (apex.failure != Failure::none) return fail(apex.failure);
  result.ok = true;
  result.apex = apex.apex;
  result.flight_time = s0.t + apex.rise_time;
  result.l0_stance = l0;
  if (rows.active()) {
    double t_apex = result.flight_time + result.stance_time;  // as the trajectory adds it up
    rows.ballistic(lo.t, lo.x, lo.y, lo.vx, lo.vy, t_apex);
    rows.flight(t_apex, apex.apex.x, apex.apex.y, apex.apex.vx, 0.0);
  }
  return result;
}

}  // namespace hoplab
