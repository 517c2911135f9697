#include "hoplab/slip/hybrid_step.hpp"

#include <cmath>
#include <optional>
#include <vector>

#include "hoplab/core/errors.hpp"
#include "hoplab/model/foothold.hpp"
#include "hoplab/slip/flight.hpp"
#include "row_writer.hpp"

namespace hoplab {
namespace {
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
  return {params.m,
          params.g,
          params.l0,
          s.rtol.value_or(default_rtol(s.integrator)),
          s.atol.value_or(default_atol(s.integrator)),
          params.edge};
}

std::vector<std::string> hybrid_trajectory_columns() {
  return {"t",      "x", "y",     "vx",    "vy",    "phase",    "foot_x",
          "foot_y", "l", "F_leg", "E_kin", "E_pot", "E_spring", "E_total"};
}

void check_step_input(const Apex& start, const StepCommand& command) {
  check_apex(start);
  validate(command);
}

namespace {

// One apex-to-apex step: descent to touchdown, the reset, stance, rise to the next apex.
class HybridStep {
 public:
  HybridStep(const HybridSystem& system, StanceIntegrator& stance, const Apex& start,
             const StepCommand& command, double k, const Terrain& terrain, StepRecorder* recorder,
             const TouchdownReset& reset)
      : system_(system),
        stance_(stance),
        start_(start),
        command_(command),
        k_(k),
        terrain_(terrain),
        recorder_(recorder),
        reset_(reset),
        rows_(recorder, system.m, system.g, system.l0, command.alpha) {}

  StepResult run() {
    if (!descend() || !stand() || !rise()) return result_;
    result_.ok = true;
    return result_;
  }

 private:
  bool fail(Failure failure, const std::string& detail = {}) {
    result_.ok = false;
    result_.failure = failure;
    result_.detail = detail.empty() ? failure_text(failure) : detail;
    return false;
  }

  // Closed-form flight to touchdown, the edge rule, and the model's reset.
  bool descend() {
    const double g = system_.g;
    TouchdownOutcome td =
        flight_to_touchdown(start_, command_.alpha, system_.l0, g, terrain_, flight_horizon);
    if (td.failure == Failure::none) {
      const EventState& s = td.state;
      if (gap_at(terrain_, s.foot_x))
        td.failure = Failure::in_gap;
      else if (!system_.edge.allow_edge_contact &&
               !foothold_clear(terrain_, start_, s, g, system_.edge.foot_radius,
                               system_.edge.foot_radius))
        td.failure = Failure::edge_contact;
      else if (auto t = terrain_.first_contact({start_.x, start_.y, start_.vx, 0.0, g}, 0.0, s.t)) {
        early_row();
        return fail(Failure::fall, cog_in_ground(*t, "descent"));
      } else {
        after_ = reset_.reset(s, command_, k_);
      }
    }
    if (rows_.active() && recorder_->include_start)
      rows_.flight(0.0, start_.x, start_.y, start_.vx, 0.0);
    if (rows_.active()) rows_.skip_to(0.0);
    if (td.failure == Failure::edge_contact || td.failure == Failure::in_gap) {
      result_.touchdown = td.state;
      if (rows_.active()) rows_.ballistic(0.0, start_.x, start_.y, start_.vx, 0.0, td.state.t);
      return fail(td.failure, foothold_failure(td.failure, td.state));
    }
    if (td.failure != Failure::none) return fail(td.failure);
    result_.touchdown = td.state;
    const EventState& s0 = td.state;
    const LegSpring& spring = after_->spring;
    result_.dl = after_->dl;
    result_.loss = after_->loss;
    result_.l0_stance = spring.rest_length();
    if (rows_.active()) {
      rows_.ballistic(0.0, start_.x, start_.y, start_.vx, 0.0, s0.t);
      bool impact =
          after_->vx != s0.vx || after_->vy != s0.vy || spring.rest_length() != system_.l0;
      if (impact) rows_.flight(s0.t, s0.x, s0.y, s0.vx, s0.vy);
      rows_.stance(s0.t, s0.x, s0.y, after_->vx, after_->vy, s0.foot_x, s0.foot_y, spring);
      rows_.skip_to(s0.t);
    }
    return true;
  }

  // Why the touchdown at `s` is no foothold: inside a gap, or at a step edge.
  std::string foothold_failure(Failure failure, const EventState& s) const {
    const std::string at = "the foot touched down at x = " + format_number(s.foot_x) + " m";
    if (failure == Failure::in_gap) {
      const GapInterval& gap = *gap_at(terrain_, s.foot_x);
      return at + ", inside the gap [" + format_number(gap.begin) + ", " + format_number(gap.end) +
             "] m of the terrain";
    }
    return at + ", on a riser's face or within the foot radius " +
           format_number(system_.edge.foot_radius) + " m of a step edge";
  }

  // The start row of a step that fails before its touchdown.
  void early_row() {
    if (rows_.active() && recorder_->include_start)
      rows_.flight(0.0, start_.x, start_.y, start_.vx, 0.0);
  }

  std::string cog_in_ground(double t, const char* phase) const {
    return "the CoG met the ground in the " + std::string(phase) + " at t = " + format_number(t) +
           " s";
  }

  // Stance (eq. 1) in foot-relative coordinates, to lift-off at the stance rest length.
  bool stand() {
    const EventState& s0 = result_.touchdown;
    const LegSpring& spring = after_->spring;
    StanceProblem problem;
    problem.m = system_.m;
    problem.g = system_.g;
    problem.spring = spring;
    problem.start = {s0.x - s0.foot_x, s0.y - s0.foot_y, after_->vx, after_->vy};
    problem.horizon = 20 * M_PI / std::sqrt(spring.stiffness_at_rest() / system_.m);
    problem.rtol = system_.rtol;
    problem.atol = system_.atol;
    std::vector<std::pair<double, StanceState>> samples;
    StanceSampling sampling;
    if (rows_.active()) {
      sampling.first = rows_.next_sample() - s0.t;
      sampling.dt = recorder_->dt;
      sampling.emit = [&](double t, const StanceState& s) { samples.emplace_back(t, s); };
    }
    const StanceOutcome outcome = stance_.integrate(problem, rows_.active() ? &sampling : nullptr);
    EventState& lo = result_.liftoff;
    lo.t = s0.t + outcome.t;
    lo.foot_x = s0.foot_x;
    lo.foot_y = s0.foot_y;
    lo.x = s0.foot_x + outcome.state[0];
    lo.y = s0.foot_y + outcome.state[1];
    lo.vx = outcome.state[2];
    lo.vy = outcome.state[3];
    result_.stance_time = outcome.t;
    if (rows_.active()) {
      for (const auto& [t, s] : samples) {
        if (t >= outcome.t - RowWriter::event_margin) break;
        rows_.stance(s0.t + t, s0.foot_x + s[0], s0.foot_y + s[1], s[2], s[3], s0.foot_x, s0.foot_y,
                     spring);
      }
      rows_.stance(lo.t, lo.x, lo.y, lo.vx, lo.vy, lo.foot_x, lo.foot_y, spring);
      rows_.skip_to(lo.t);
    }
    if (Failure failure = failure_of(outcome.end); failure != Failure::none) return fail(failure);
    if (!(lo.y > terrain_.height(lo.x)))
      return fail(Failure::fall,
                  "the CoG is in the ground at lift-off, x = " + format_number(lo.x) + " m");
    return true;
  }

  // Closed-form flight from lift-off to the next apex; the CoG must stay above the ground.
  bool rise() {
    const EventState& lo = result_.liftoff;
    const ApexOutcome apex = flight_to_apex(lo, system_.g);
    if (apex.failure != Failure::none) return fail(apex.failure);
    if (auto t = terrain_.first_contact({lo.x, lo.y, lo.vx, lo.vy, system_.g}, 0.0, apex.rise_time))
      return fail(Failure::fall, cog_in_ground(lo.t + *t, "rise to the apex"));
    result_.apex = apex.apex;
    result_.flight_time = result_.touchdown.t + apex.rise_time;
    if (rows_.active()) {
      double t_apex = result_.flight_time + result_.stance_time;  // as the trajectory adds it up
      rows_.ballistic(lo.t, lo.x, lo.y, lo.vx, lo.vy, t_apex);
      rows_.flight(t_apex, apex.apex.x, apex.apex.y, apex.apex.vx, 0.0);
    }
    return true;
  }

  const HybridSystem& system_;
  StanceIntegrator& stance_;
  const Apex& start_;
  const StepCommand& command_;
  const double k_;
  const Terrain& terrain_;
  StepRecorder* recorder_;
  const TouchdownReset& reset_;
  RowWriter rows_;
  StepResult result_;
  std::optional<StanceStart> after_;
};

}  // namespace

StepResult hybrid_step(const HybridSystem& system, StanceIntegrator& stance, const Apex& start,
                       const StepCommand& command, double k, const Terrain& terrain,
                       StepRecorder* recorder, const TouchdownReset& reset) {
  return HybridStep(system, stance, start, command, k, terrain, recorder, reset).run();
}

}  // namespace hoplab
