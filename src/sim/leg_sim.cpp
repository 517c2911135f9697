#include "hoplab/sim/leg_sim.hpp"

#include <cmath>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/interrupt.hpp"
#include "hoplab/leg/inverse_kinematics.hpp"
#include "hoplab/leg/kinematics.hpp"
#include "hoplab/sim/flight_controller.hpp"
#include "hoplab/sim/stance_controller.hpp"
#include "hoplab/sim/terrain_geoms.hpp"
#include "hoplab/slipic/slipic_model.hpp"

namespace hoplab {
namespace {

constexpr double kMaxSpeed = 100;        // m/s of the CoG before a run counts as diverged
constexpr double kMaxJointRate = 1000;   // rad/s
constexpr double kHeightfieldLead = 10;  // m of heightfield behind the start

enum class Phase { rising, descending, stance };

StepCommand checked_command(const StepCommand& c) {
  require_finite("alpha", c.alpha);
  if (!(std::abs(c.alpha) < M_PI / 2))
    throw InputError("alpha", "in (-pi/2, pi/2)", format_number(c.alpha));
  if (c.k) require_positive("k", *c.k);
  require_finite("dE", c.dE);
  return c;
}

EventState event_state(double t, const Vec2& cog, const Vec2& v, const Vec2& foot) {
  return {t, cog.x(), cog.y(), v.x(), v.y(), foot.x(), foot.y()};
}

std::string diverged_reason(const LegState& s, const Vec2& v_cog, double body_clearance) {
  if (!s.q.allFinite() || !s.qd.allFinite()) return "the state is not finite";
  if (!(v_cog.norm() <= kMaxSpeed)) return "the CoG speed exceeds 100 m/s";
  if (!(s.qd.tail<2>().cwiseAbs().maxCoeff() <= kMaxJointRate))
    return "a joint rate exceeds 1000 rad/s";
  if (!(body_clearance > 0)) return "the main body is below the ground";
  return {};
}

// The SLIPic CoG of one hop, recorded from the hop's start apex and interpolated in time.
class ReferenceTrack {
 public:
  void start(StepModel& model, const Apex& apex, const StepCommand& command, const Terrain& terrain,
             double t_start, double row_dt) {
    trace_ = Trace(model.trajectory_columns());
    index_ = 0;
    if (!(apex.vx >= 0)) return;  // SLIPic runs forward only; the reference stays empty
    StepRecorder recorder{&trace_, row_dt, t_start, true};
    model.step(apex, command, terrain, &recorder);
  }
  // Linear interpolation at t (times ascending; NaN outside the recorded hop).
  Vec2 at(double t) {
    const std::vector<double>& time = trace_.column(0);
    // A reference step that failed at once may have a single row: nothing to interpolate.
    if (time.size() < 2 || t < time.front() || t > time.back()) return Vec2(NAN, NAN);
    while (index_ + 2 < time.size() && time[index_ + 1] < t) ++index_;
    const double t0 = time[index_], t1 = time[index_ + 1];
    const double w = t1 > t0 ? (t - t0) / (t1 - t0) : 1.0;
    const std::vector<double>&x = trace_.column(1), &y = trace_.column(2);
    return {x[index_] + w * (x[index_ + 1] - x[index_]),
            y[index_] + w * (y[index_ + 1] - y[index_])};
  }

 private:
  Trace trace_{{"t", "x", "y"}};  // columns t, x, y first (hybrid_trajectory_columns)
  std::size_t index_ = 0;
};

}  // namespace

std::vector<std::string> legsim_trace_columns() {
  return {"t",        "hop",          "phase",         "x_body",          "y_body",    "phi_hip",
          "phi_knee", "phi_hip_rate", "phi_knee_rate", "cog_x",           "cog_y",     "cog_vx",
          "cog_vy",   "tau_hip",      "tau_knee",      "knee_deflection", "foot_x",    "foot_y",
          "foot_fx",  "foot_fy",      "slipping",      "E_kin",           "E_kin_cog", "E_pot",
          "E_spring", "E_total",      "cog_ref_x",     "cog_ref_y"};
}

std::vector<std::string> legsim_trace_units() {
  return {"s", "",    "",    "m",   "m",   "rad", "rad", "rad/s", "rad/s", "m",
          "m", "m/s", "m/s", "N m", "N m", "rad", "m",   "m",     "N",     "N",
          "",  "J",   "J",   "J",   "J",   "J",   "m",   "m"};
}

LegSim::LegSim(const LegSimParams& params) : params_(params) {
  validate(params_);
  world_ = std::make_unique<LegWorld>(params_.leg, params_.g, params_.foot_radius);
  reference_ = slipic_model(equivalent_slipic(params_)).clone();
}

LegSim::~LegSim() = default;

LegSimResult LegSim::run(const Apex& start, double alpha, int steps, const Terrain& terrain) {
  return run(
      start, [alpha](int, const Apex&) { return alpha; }, steps, terrain);
}

LegSimResult LegSim::run(const Apex& start, const AlphaLaw& alpha, int steps,
                         const Terrain& terrain) {
  CommandLaw command = [&alpha](int hop, const Apex& apex) {
    StepCommand c;
    c.alpha = alpha(hop, apex);
    return c;
  };
  return run(start, command, steps, terrain);
}

LegSimResult LegSim::run(const Apex& start, const CommandLaw& command, int steps,
                         const Terrain& terrain) {
  if (steps < 1) throw InputError("steps", ">= 1", std::to_string(steps));
  require_finite("x", start.x);
  require_finite("y", start.y);
  require_nonnegative("vx", start.vx);
  const LegSimParams& p = params_;
  const LegParams& leg = p.leg;
  const double dt = p.dt, m = leg.total_mass(), g = p.g;
  const double l_max = leg_length_range(leg).l_max;
  const double k_model = stiffness_at_rest(p.spring, p.l0);
  const double stance_horizon = 20 * M_PI / std::sqrt(k_model / m);
  LegWorld& world = *world_;

  LegSimResult out;
  out.trace.metadata()["model"] = to_json(p);
  TerrainGeoms ground(terrain, p.foot_radius, start.x - kHeightfieldLead);
  StanceController stance(p);
  FlightController flight(leg, g, p.flight_bandwidth);

  int hop_number = 1;
  HopRecord hop;
  hop.command = checked_command(command(1, start));
  StepCommand next_command = hop.command;
  const Posture posture = posture_at_cog(leg, hop.command.alpha, p.l0, Vec2(start.x, start.y));
  Vec4 qd0;
  qd0 << start.vx, 0, 0, 0;
  world.set_state(posture.q, qd0);
  flight.set_target(posture.q.tail<2>());
  const double reference_dt = p.trace_dt > 0 ? p.trace_dt : dt;
  ReferenceTrack reference;
  reference.start(*reference_, start, hop.command, terrain, 0.0, reference_dt);

  auto finish = [&](Failure failure, const std::string& detail) {
    out.ok = false;
    out.failure = failure;
    out.detail = "hop " + std::to_string(hop_number) + ": " + detail;
    hop.step.ok = false;
    hop.step.failure = failure;
    hop.step.detail = detail;
    out.hops.push_back(hop);
    return out;
  };
  const Vec2 foot0 = world.foot_position();
  if (!(foot0.y() > terrain.height(foot0.x())))
    return finish(Failure::apex_below_touchdown, "the apex is too low to place the leg at alpha");

  Phase phase = Phase::descending;
  double hop_start = 0, phase_start = 0;  // s
  double knee_reference = posture.q[3];
  bool foot_clear = true, row_due = true, slipping = false;
  int stance_steps = 0;
  Vec2 normal(0, 1), foot = Vec2::Zero();
  long next_row = 0;  // the next row is due at next_row * trace_dt

  double t = 0;
  for (long n = 0;; ++n) {
    if (n % 1024 == 0) poll_interrupt();
    out.ode_steps = n;
    const LegState s = world.state();
    const Vec2 cog = cog_position(leg, s.q), v = cog_jacobian(leg, s.q) * s.qd;
    const std::string reason = diverged_reason(s, v, s.q[1] - terrain.height(s.q[0]));
    if (!reason.empty()) return finish(Failure::diverged, "diverged: " + reason);

    if (phase == Phase::rising && v.y() <= 0) {
      // The apex lies between the last step and this one; the CoG is ballistic in flight.
      const double t_apex = t + v.y() / g;
      hop.step.ok = true;
      hop.step.apex = {cog.x() + v.x() * v.y() / g, cog.y() + v.y() * v.y() / (2 * g), v.x()};
      hop.step.flight_time = t_apex - hop_start - hop.step.stance_time;
      out.hops.push_back(hop);
      if (hop_number == steps)
        row_due = true;
      else {
        const Apex apex = hop.step.apex;
        ++hop_number;
        hop = HopRecord{};
        hop.command = next_command;
        hop_start = t_apex;
        reference.start(*reference_, apex, hop.command, terrain, t_apex, reference_dt);
        phase = Phase::descending;
        phase_start = t;
      }
    }
    if (phase == Phase::descending && t - phase_start > p.flight_horizon)
      return finish(Failure::no_touchdown,
                    "the foot did not meet the terrain within the flight horizon");

    double spring_energy = 0;
    Vec2 ground_force = Vec2::Zero();
    slipping = false;
    if (phase == Phase::stance) {
      const Vec2 r = cog - foot;
      const double l = r.norm(), l_rate = r.dot(v) / l;
      spring_energy = stance.spring().energy(l);
      ground_force = world.foot_force();
      const double F_n = ground_force.dot(normal);
      const double F_t = (ground_force - F_n * normal).norm();
      if (stance_steps > 0 && F_n > 0) {
        const double ratio = F_t / F_n;
        hop.max_friction_ratio = std::max(hop.max_friction_ratio, ratio);
        slipping = ratio > p.mu;
        hop.slipping_steps += slipping;
      }
      if (!(cog.y() > foot.y())) return finish(Failure::fall, "the CoG reached the foot height");
      const bool spring_released = l >= stance.spring().rest_length() && l_rate > 0;
      if (stance_steps > 1 && (spring_released || F_n <= 0)) {
        world.release_foot();
        hop.step.liftoff = event_state(t, cog, v, foot);
        hop.step.stance_time = t - hop.step.touchdown.t;
        if (!(v.y() > 0))
          return finish(Failure::no_apex,
                        "lift-off with a downward velocity: there is no next apex");
        phase = Phase::rising;
        phase_start = t;
        foot_clear = false;
        row_due = true;
        spring_energy = 0;
        ground_force.setZero();
        if (hop_number < steps) {
          const Apex predicted{cog.x() + v.x() * v.y() / g, cog.y() + v.y() * v.y() / (2 * g),
                               v.x()};
          next_command = checked_command(command(hop_number + 1, predicted));
        }
        const Posture target = posture_at_cog(leg, next_command.alpha, p.l0, Vec2::Zero());
        flight.set_target(target.q.tail<2>());
        knee_reference = target.q[3];
      } else if (t - hop.step.touchdown.t > stance_horizon) {
        return finish(Failure::no_liftoff, "the leg did not lift off within the stance horizon");
      }
    }

    Vec2 tau;
    try {
      tau = phase == Phase::stance ? stance.torque(s) : flight.torque(s);
    } catch (const InputError& e) {
      return finish(Failure::diverged,
                    std::string("diverged: singular posture (") + e.what() + ")");
    }

    const bool last_row = phase == Phase::rising && hop_number == steps && v.y() <= 0;
    // The touchdown row holds the pre-impact state (the impact acts in the next step): a flight
    // row, as the spring's pre-compression only replaces the loss from then on.
    const bool stance_row = phase == Phase::stance && stance_steps > 0;
    if (row_due || t >= next_row * p.trace_dt - 1e-9 * dt) {
      const Vec2 foot_now = world.foot_position();
      const double E_kin_cog = 0.5 * m * v.squaredNorm(), E_pot = m * g * cog.y();
      if (!stance_row) spring_energy = 0;
      const Vec2 cog_ref = reference.at(t);
      const double values[28] = {t,
                                 double(hop_number),
                                 stance_row ? 1.0 : 0.0,
                                 s.q[0],
                                 s.q[1],
                                 s.q[2],
                                 s.q[3],
                                 s.qd[2],
                                 s.qd[3],
                                 cog.x(),
                                 cog.y(),
                                 v.x(),
                                 v.y(),
                                 tau[0],
                                 tau[1],
                                 s.q[3] - knee_reference,
                                 foot_now.x(),
                                 foot_now.y(),
                                 ground_force.x(),
                                 ground_force.y(),
                                 slipping ? 1.0 : 0.0,
                                 world.kinetic_energy(),
                                 E_kin_cog,
                                 E_pot,
                                 spring_energy,
                                 E_kin_cog + E_pot + spring_energy,
                                 cog_ref.x(),
                                 cog_ref.y()};
      out.trace.push(values, 28);
      row_due = false;
      if (p.trace_dt > 0) next_row = static_cast<long>(std::floor(t / p.trace_dt + 1e-6)) + 1;
    }
    if (last_row) return out;

    const BodySnapshot before = world.snapshot();
    const Vec2 foot_before = world.foot_position();
    world.apply_torques(tau);
    world.step(dt);
    t += dt;
    if (phase == Phase::stance) {
      ++stance_steps;
      continue;
    }
    const std::optional<FootContact> contact = world.foot_contact(ground);
    if (!contact) {
      foot_clear = true;
      continue;
    }
    if (phase == Phase::rising || !foot_clear || !(world.foot_velocity().y() < 0)) continue;
    // Touchdown inside the step: repeat it up to the moment the foot point meets the terrain
    // (linear in the clearance), so the foot is pinned on the surface, not below it.
    const Vec2 foot_after = world.foot_position();
    const double clearance_before = foot_before.y() - terrain.height(foot_before.x());
    const double clearance_after = foot_after.y() - terrain.height(foot_after.x());
    if (clearance_before > 0 && clearance_after < 0) {
      const double fraction = clearance_before / (clearance_before - clearance_after);
      world.restore(before);
      world.apply_torques(tau);
      world.step(fraction * dt);
      t += (fraction - 1) * dt;
    }
    const LegState pre = world.state();
    const double t_touchdown = t;
    world.pin_foot();
    foot = world.foot_position();
    hop.step.touchdown =
        event_state(t_touchdown, cog_position(leg, pre.q), cog_jacobian(leg, pre.q) * pre.qd, foot);
    const StanceImpact pc =
        stance.touchdown(pre, foot, hop.command.k.value_or(k_model), hop.command.dE);
    hop.step.dl = pc.dl;
    hop.step.loss = pc.loss;
    hop.step.l0_stance = pc.rest;
    hop.step.flight_time = t_touchdown - hop_start;
    if (!(pc.rest < l_max))
      return finish(Failure::no_liftoff, "the stance rest length l0+ = " + format_number(pc.rest) +
                                             " m is beyond the leg's reach " +
                                             format_number(l_max) + " m");
    phase = Phase::stance;
    phase_start = t_touchdown;
    stance_steps = 0;
    normal = contact->normal;
    knee_reference = pre.q[3];
    row_due = true;
  }
}

}  // namespace hoplab
