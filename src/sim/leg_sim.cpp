#include "hoplab/sim/leg_sim.hpp"

#include <cmath>
#include <tuple>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/interrupt.hpp"
#include "hoplab/core/units.hpp"
#include "hoplab/leg/inverse_kinematics.hpp"
#include "hoplab/leg/kinematics.hpp"
#include "hoplab/model/foothold.hpp"
#include "hoplab/sim/actuators.hpp"
#include "hoplab/sim/flight_controller.hpp"
#include "hoplab/sim/ode_init.hpp"
#include "hoplab/sim/reference_track.hpp"
#include "hoplab/sim/stance_controller.hpp"
#include "hoplab/sim/terrain_contact.hpp"
#include "hoplab/slipic/slipic_model.hpp"

namespace hoplab {
namespace {

constexpr double kMaxSpeed = 100;       // m/s of the CoG before a run counts as diverged
constexpr double kMaxJointRate = 1000;  // rad/s
constexpr double kMaxTorque = 1e7;      // N m: beyond it a demand is numerical, not physical
// Friction is judged while the normal force is at least this part of the stance's peak.
constexpr double kJudgedNormalFraction = 0.05;
// A lift-off by the ground letting go is early when the leg is still short of l0+ by more than
// this part of the stance's compression (l0+ minus the shortest leg).
constexpr double kEarlyLiftoffShortfall = 0.01;
// A foot sphere touches a riser's face with its centre one radius from it: an edge contact is a
// touchdown within this many radii of a riser.
constexpr double kEdgeReach = 1 + 1e-6;
// m: the ground acts on a flight foot this close to it (the touchdown lands the foot on it).
constexpr double kContactMargin = 1e-7;
// m: and on a stance foot this close. ODE's contact holds the foot at velocity level; its
// position update turns the shank about its CoM, which lifts the foot point by dt^2 w^2 d / 2 a
// step (w the shank's rate, d the foot's distance to the shank's CoM), a few 1e-8 m, never
// pulled back (the contact cannot pull). Over a stance that is tens of micrometres.
constexpr double kStanceContactLayer = 1e-3;
enum class Phase { rising, descending, stance };

StepCommand checked_command(const StepCommand& c) {
  validate(c);
  return c;
}

EventState event_state(double t, const Vec2& cog, const Vec2& v, const Vec2& foot) {
  return {t, cog.x(), cog.y(), v.x(), v.y(), foot.x(), foot.y()};
}

// The apex of the ballistic flight from (cog, v), v.y() >= 0.
Apex ballistic_apex(const Vec2& cog, const Vec2& v, double g) {
  return {cog.x() + v.x() * v.y() / g, cog.y() + v.y() * v.y() / (2 * g), v.x()};
}

std::string diverged_reason(const LegState& s, const Vec2& v_cog) {
  if (!s.q.allFinite() || !s.qd.allFinite()) return "the state is not finite";
  if (!(v_cog.norm() <= kMaxSpeed)) return "the CoG speed exceeds 100 m/s";
  if (!(s.qd.tail<2>().cwiseAbs().maxCoeff() <= kMaxJointRate))
    return "a joint rate exceeds 1000 rad/s";
  return {};
}

// The leg as read from ODE before a step.
struct Observation {
  LegState s;
  Vec2 cog, v;  // CoG position and velocity
};

// What a stance step measured: the virtual spring's energy and the ground's force on the foot.
struct StanceForces {
  double spring_energy = 0;
  Vec2 ground = Vec2::Zero();
  bool slipping = false;
};

// Ends a run: thrown by Run::fail once the failure is in the result.
struct RunEnded {};

// The work of one ODE step (J), from the mean of the rates before and after it: with ODE's
// constant body masses the step's change of kinetic energy is exactly dt F . v_mean per body.
struct StepWork {
  double actuator = 0, contact = 0;
};

// The leg's angle from the vertical (foot ahead > 0) and length, CoG to foot.
std::pair<double, double> leg_polar(const Vec2& cog, const Vec2& foot) {
  const Vec2 d = foot - cog;
  return {std::atan2(d.x(), -d.y()), d.norm()};
}

}  // namespace

// One run from the start apex: each ODE step observes the leg, handles the apex, the stance
// (friction, fall, lift-off), computes the torque, records a row when one is due, steps the
// world and detects the touchdown.
struct LegSim::Run {
  Run(LegSim& sim, const CommandLaw& command, int steps, const Terrain& terrain);
  LegSimResult execute(const Apex& start, const LegRunState* from);

 private:
  void simulate(const Apex& start, const LegRunState* from);
  void start_first_hop(const Apex& start, const LegRunState* from);
  // The flight's swing from the leg's state now to the touchdown posture of `next`.
  void plan_swing(const StepCommand& next, const Observation& o);
  double mechanical_energy() const;
  Observation observe() const;
  // Divergence (diverged) and a main body or CoG inside the terrain (fall).
  void check_state(const Observation& o);
  // True when the run's last apex is reached (the last hop's, or one whose next command failed).
  bool reach_apex(const Observation& o);
  StanceForces stance_step(const Observation& o);
  void lift_off(const Observation& o);
  Vec2 torque(const Observation& o);
  void record(const Observation& o, const Vec2& tau, const StanceForces& forces);
  // `rates`: the joint rates as observed before the step (the world's state until it steps).
  void advance(const Vec2& tau, const Vec2& rates);
  // One ODE step of h (s) with the ground's contact where the foot touches it, from joint rates
  // `rates0`.
  StepWork step_world(const Vec2& tau, double h, const Vec2& rates0);
  void book(const StepWork& work);
  // The descending foot met the ground in the step just taken (its work `work`): the touchdown,
  // the step repeated up to the moment of contact when the foot went inside.
  void meet_ground(const Vec2& tau, const Vec2& rates, const BodySnapshot& before,
                   const Vec2& foot_before, StepWork work);
  void touch_down(const FootContact& contact);
  // Ends the run with a failure in the current hop (fail: and stops it, throwing RunEnded).
  void end(Failure failure, const std::string& detail);
  [[noreturn]] void fail(Failure failure, const std::string& detail);

  const LegSimParams& p_;
  const LegParams& leg_;
  LegWorld& world_;
  const StepModel& reference_model_;
  StepData& reference_data_;
  const CommandLaw& command_;
  const int steps_;
  const Terrain& terrain_;
  const double dt_, m_, g_, l_max_, k_model_, stance_horizon_, reference_dt_;

  LegSimResult out_;
  TerrainContact ground_;
  StanceController stance_;
  FlightController flight_;
  ReferenceTrack reference_;

  int hop_number_ = 1;
  HopRecord hop_;
  StepCommand next_command_;
  double hop_energy_ = 0;  // J, mechanical energy at the hop's start
  Phase phase_ = Phase::descending;
  double t_ = 0, hop_start_ = 0, phase_start_ = 0;  // s
  double knee_reference_ = 0;
  bool foot_clear_ = true, row_due_ = true;
  bool sliding_ = false;  // the foot slid along the ground in the last step
  int stance_steps_ = 0;
  double peak_normal_force_ = 0;    // N, of this stance so far (after the impact step)
  double shortest_leg_ = INFINITY;  // m, of this stance so far
  Vec2 normal_ = Vec2(0, 1), foot_ = Vec2::Zero();
  std::vector<GroundContact> touching_;  // the ground's contacts of the step (kept: no allocation)
  long next_row_ = 0;                    // the next row is due at next_row_ * trace_dt
  // The next hop's command failed at lift-off: the run ends at the apex, with this hop intact.
  std::optional<std::pair<Failure, std::string>> next_failure_;
};

LegSim::Run::Run(LegSim& sim, const CommandLaw& command, int steps, const Terrain& terrain)
    : p_(sim.params_),
      leg_(p_.leg),
      world_(*sim.world_),
      reference_model_(*sim.reference_),
      reference_data_(*sim.reference_data_),
      command_(command),
      steps_(steps),
      terrain_(terrain),
      dt_(p_.dt),
      m_(leg_.total_mass()),
      g_(p_.g),
      l_max_(leg_length_range(leg_).l_max),
      k_model_(stiffness_at_rest(p_.spring, p_.l0)),
      stance_horizon_(20 * M_PI / std::sqrt(k_model_ / m_)),
      reference_dt_(p_.trace_dt > 0 ? p_.trace_dt : p_.dt),
      ground_(terrain, p_.foot_radius),
      stance_(p_),
      flight_(leg_, g_, p_.flight_bandwidth) {
  out_.trace.metadata()["model"] = to_json(p_);
}

void LegSim::Run::start_first_hop(const Apex& start, const LegRunState* from) {
  hop_.command = checked_command(command_(1, start));
  next_command_ = hop_.command;
  const Posture posture = posture_at_cog(leg_, hop_.command.alpha, p_.l0, Vec2(start.x, start.y));
  knee_reference_ = posture.q[3];
  if (!from) {
    Vec4 qd0;
    qd0 << start.vx, 0, 0, 0;
    world_.set_state(posture.q, qd0);
    flight_.set_swing(SwingTrajectory::hold(hop_.command.alpha, p_.l0));
  } else {
    const Vec2 shift(start.x - from->apex.x, start.y - from->apex.y);
    world_.set_state(posture.q, Vec4::Zero());  // clears any contact
    world_.restore(LegWorld::moved(from->bodies, shift, start.vx - from->apex.vx));
    foot_clear_ = from->foot_clear;
    // The swing goes on where it was aimed at this command's alpha, or turns to it.
    if (from->swing_alpha == hop_.command.alpha)
      flight_.set_swing(from->swing.shifted(-from->t));
    else
      plan_swing(hop_.command, observe());
  }
  hop_energy_ = mechanical_energy();
  reference_.start(reference_model_, reference_data_, start, hop_.command, terrain_, 0.0,
                   reference_dt_);
}

void LegSim::Run::plan_swing(const StepCommand& next, const Observation& o) {
  SwingSpec spec;
  spec.t0 = t_;
  spec.cog = o.cog;
  spec.cog_velocity = o.v;
  spec.g = g_;
  const Vec2 foot = world_.foot_position();
  const Vec2 d = foot - o.cog, d_rate = world_.foot_velocity() - o.v;
  std::tie(spec.phi, spec.l) = leg_polar(o.cog, foot);
  spec.phi_rate = (d.x() * d_rate.y() - d.y() * d_rate.x()) / d.squaredNorm();
  spec.l_rate = d.dot(d_rate) / spec.l;
  spec.alpha = next.alpha;
  spec.l_touchdown = p_.l0;
  // Where the foot will land: the ballistic CoG's touchdown over the terrain found there.
  const double foot_x = o.cog.x() + d.x();
  double landing_x = foot_x;
  for (int i = 0; i < 3; ++i) {
    spec.touchdown_height = terrain_.height(landing_x);
    const double t = time_to_touchdown(spec);
    if (!std::isfinite(t)) break;
    landing_x = o.cog.x() + o.v.x() * t + p_.l0 * std::sin(next.alpha);
  }
  spec.ground = ground_.highest(std::min(foot_x, o.cog.x()), std::max(landing_x, o.cog.x()));
  spec.clearance = p_.clearance;
  const LegLengthRange range = leg_length_range(leg_);
  spec.l_shortest = range.l_min + 0.1 * (range.l_max - range.l_min);
  spec.l_longest = flight_.longest_length();
  flight_.set_swing(SwingTrajectory::plan(spec));
  knee_reference_ = posture_at_cog(leg_, next.alpha, p_.l0, Vec2::Zero()).q[3];
}

double LegSim::Run::mechanical_energy() const {
  return world_.kinetic_energy() + m_ * g_ * world_.cog_position().y();
}

void LegSim::Run::end(Failure failure, const std::string& detail) {
  out_.ok = false;
  out_.failure = failure;
  out_.detail = "hop " + std::to_string(hop_number_) + ": " + detail;
  out_.hop = hop_number_;
  hop_.step.ok = false;
  hop_.step.failure = failure;
  hop_.step.detail = detail;
  out_.hops.push_back(hop_);
}

void LegSim::Run::fail(Failure failure, const std::string& detail) {
  end(failure, detail);
  throw RunEnded{};
}

LegSimResult LegSim::Run::execute(const Apex& start, const LegRunState* from) {
  try {
    simulate(start, from);
  } catch (const RunEnded&) {
  } catch (...) {
    // A command that could not be given, a dE the stance cannot take, Ctrl-C.
    std::string reason;
    const Failure failure = failure_of_current_exception(reason);
    end(failure, reason);
  }
  return out_;
}

void LegSim::Run::simulate(const Apex& start, const LegRunState* from) {
  start_first_hop(start, from);
  const Vec2 foot0 = world_.foot_position();
  if (!(foot0.y() > terrain_.height(foot0.x())))
    fail(Failure::apex_below_touchdown, failure_text(Failure::apex_below_touchdown));
  for (long n = 0;; ++n) {
    if (n % 1024 == 0) poll_interrupt();
    out_.ode_steps = n;
    const Observation o = observe();
    check_state(o);
    const bool last_apex = reach_apex(o);
    if (phase_ == Phase::descending && t_ - phase_start_ > p_.flight_horizon)
      fail(Failure::no_touchdown, failure_text(Failure::no_touchdown));
    const StanceForces forces = phase_ == Phase::stance ? stance_step(o) : StanceForces{};
    const Vec2 tau = torque(o);
    record(o, tau, forces);
    if (last_apex && next_failure_) {
      ++hop_number_;  // the hop whose command failed
      hop_ = HopRecord{};
      fail(next_failure_->first, next_failure_->second);
    }
    if (last_apex) return;
    advance(tau, o.s.qd.tail<2>());
  }
}

Observation LegSim::Run::observe() const {
  Observation o;
  o.s = world_.state();
  const CogMotion cog = cog_motion(leg_, o.s.q, o.s.qd);
  o.cog = cog.position;
  o.v = cog.velocity;
  return o;
}

void LegSim::Run::check_state(const Observation& o) {
  const std::string reason = diverged_reason(o.s, o.v);
  if (!reason.empty()) fail(Failure::diverged, "diverged: " + reason);
  auto in_ground = [&](const char* what, double x, double y) {
    if (!(y > terrain_.height(x)))
      fail(Failure::fall,
           std::string("the ") + what + " entered the ground at x = " + format_number(x) + " m");
  };
  in_ground("main body", o.s.q[0], o.s.q[1]);
  in_ground("CoG", o.cog.x(), o.cog.y());
}

bool LegSim::Run::reach_apex(const Observation& o) {
  if (!(phase_ == Phase::rising && o.v.y() <= 0)) return false;
  // The apex lies between the last step and this one; the CoG is ballistic in flight.
  const double t_apex = t_ + o.v.y() / g_;
  hop_.step.ok = true;
  hop_.step.apex = ballistic_apex(o.cog, o.v, g_);
  hop_.step.flight_time = t_apex - hop_start_ - hop_.step.stance_time;
  const double energy = mechanical_energy();
  hop_.energy_residual = energy - hop_energy_ - hop_.actuator_work - hop_.contact_work;
  hop_energy_ = energy;
  out_.hops.push_back(hop_);
  if (hop_number_ == steps_ || next_failure_) {
    if (!next_failure_)
      out_.end = LegRunState{hop_.step.apex,  world_.snapshot(),  foot_clear_, t_,
                             flight_.swing(), next_command_.alpha};
    row_due_ = true;  // the apex row, then the run ends
    return true;
  }
  const Apex apex = hop_.step.apex;
  ++hop_number_;
  hop_ = HopRecord{};
  hop_.command = next_command_;
  hop_start_ = t_apex;
  reference_.start(reference_model_, reference_data_, apex, hop_.command, terrain_, t_apex,
                   reference_dt_);
  phase_ = Phase::descending;
  phase_start_ = t_;
  return false;
}

StanceForces LegSim::Run::stance_step(const Observation& o) {
  StanceForces forces;
  foot_ = world_.foot_position();  // a sliding foot moves
  stance_.set_foot(foot_);
  const Vec2 r = o.cog - foot_;
  const double l = r.norm(), l_rate = r.dot(o.v) / l;
  forces.spring_energy = stance_.spring().energy(l);
  forces.ground = world_.foot_force();
  const double F_n = forces.ground.dot(normal_);
  const double F_t = (forces.ground - F_n * normal_).norm();
  if (stance_steps_ == 1 && F_n > 0) {  // the touchdown impulse, P = F dt
    hop_.impact_friction_ratio = F_t / F_n;
    hop_.sliding_impact = sliding_;
  }
  // The impact step's force is the impulse of eq. 5; the stance's own peak comes after it.
  if (stance_steps_ > 1) peak_normal_force_ = std::max(peak_normal_force_, F_n);
  shortest_leg_ = std::min(shortest_leg_, l);
  // Friction is judged while the normal force is a meaningful part of its peak: as it fades to
  // zero at lift-off, any tangential force reads as sliding.
  if (stance_steps_ > 0 && F_n > 0 && F_n >= kJudgedNormalFraction * peak_normal_force_) {
    hop_.max_friction_ratio = std::max(hop_.max_friction_ratio, F_t / F_n);
    forces.slipping = sliding_;
    hop_.slipping_steps += forces.slipping;
  }
  if (!(o.cog.y() > foot_.y())) fail(Failure::fall, failure_text(Failure::fall));
  const bool spring_released = l >= stance_.spring().rest_length() && l_rate > 0;
  if (stance_steps_ > 1 && (spring_released || F_n <= 0)) {
    // The ground let go while the virtual spring still pushed: the leg did not follow eq. 12.
    const double rest = stance_.spring().rest_length();
    hop_.early_liftoff =
        !spring_released && rest - l > kEarlyLiftoffShortfall * (rest - shortest_leg_);
    lift_off(o);
    forces.spring_energy = 0;
    forces.ground.setZero();
  } else if (t_ - hop_.step.touchdown.t > stance_horizon_) {
    fail(Failure::no_liftoff, failure_text(Failure::no_liftoff));
  }
  return forces;
}

void LegSim::Run::lift_off(const Observation& o) {
  hop_.step.liftoff = event_state(t_, o.cog, o.v, foot_);
  hop_.step.stance_time = t_ - hop_.step.touchdown.t;
  if (!(o.v.y() > 0)) fail(Failure::no_apex, failure_text(Failure::no_apex));
  phase_ = Phase::rising;
  phase_start_ = t_;
  foot_clear_ = false;
  row_due_ = true;
  if (hop_number_ < steps_) {
    try {
      next_command_ = checked_command(command_(hop_number_ + 1, ballistic_apex(o.cog, o.v, g_)));
    } catch (const Interrupted&) {
      throw;
    } catch (...) {
      // The hop goes on to its apex, its swing aimed as for a repeat of itself; the next one
      // cannot start.
      std::string reason;
      const Failure failure = failure_of_current_exception(reason);
      next_failure_.emplace(failure, reason);
    }
  }
  plan_swing(next_command_, o);
}

Vec2 LegSim::Run::torque(const Observation& o) {
  Vec2 demand;
  try {
    demand = phase_ == Phase::stance ? stance_.torque(o.s) : flight_.torque(o.s, t_);
  } catch (const InputError& e) {
    fail(Failure::diverged, std::string("diverged: singular posture (") + e.what() + ")");
  }
  const double largest = demand.cwiseAbs().maxCoeff();
  // Never hand ODE a torque it cannot integrate (a NaN body aborts the process inside ODE).
  if (!(largest <= kMaxTorque))
    fail(Failure::diverged,
         "diverged: a joint torque demand of " + format_number(largest) + " N m");
  if (phase_ == Phase::stance) hop_.peak_torque = std::max(hop_.peak_torque, largest);
  hop_.peak_demand = std::max(hop_.peak_demand, largest);
  const ActuatedTorque tau = actuate(p_.actuators, demand, o.s.qd.tail<2>());
  if (!tau.saturated) return tau.applied;
  ++hop_.saturated_steps;
  if (p_.actuators.on_saturation == OnSaturation::fail) {
    const int j =
        std::abs(demand[0] - tau.applied[0]) >= std::abs(demand[1] - tau.applied[1]) ? 0 : 1;
    fail(Failure::torque_saturated,
         std::string(j == 0 ? "hip" : "knee") + " torque demand of " + format_number(demand[j]) +
             " N m exceeds the " + format_number(tau.applied[j]) + " N m its actuator gives at " +
             format_number(o.s.qd[2 + j]) + " rad/s (t = " + format_number(t_) + " s)");
  }
  return tau.applied;
}

void LegSim::Run::record(const Observation& o, const Vec2& tau, const StanceForces& forces) {
  if (!(row_due_ || t_ >= next_row_ * p_.trace_dt - 1e-9 * dt_)) return;
  // The touchdown row holds the pre-impact state (the impact acts in the next step): a flight
  // row, as the spring's pre-compression only replaces the loss from then on.
  const bool stance_row = phase_ == Phase::stance && stance_steps_ > 0;
  const double spring_energy = stance_row ? forces.spring_energy : 0;
  const Vec2 foot = world_.foot_position(), cog_ref = reference_.at(t_);
  const double E_kin_cog = 0.5 * m_ * o.v.squaredNorm(), E_pot = m_ * g_ * o.cog.y();
  using C = LegSimColumn;
  LegSimRow row;
  row[C::t] = t_;
  row[C::hop] = hop_number_;
  row[C::phase] = stance_row ? 1.0 : 0.0;
  row[C::x_body] = o.s.q[0];
  row[C::y_body] = o.s.q[1];
  row[C::phi_hip] = o.s.q[2];
  row[C::phi_knee] = o.s.q[3];
  row[C::phi_hip_rate] = o.s.qd[2];
  row[C::phi_knee_rate] = o.s.qd[3];
  row[C::cog_x] = o.cog.x();
  row[C::cog_y] = o.cog.y();
  row[C::cog_vx] = o.v.x();
  row[C::cog_vy] = o.v.y();
  row[C::tau_hip] = tau[0];
  row[C::tau_knee] = tau[1];
  row[C::knee_deflection] = o.s.q[3] - knee_reference_;
  row[C::foot_x] = foot.x();
  row[C::foot_y] = foot.y();
  row[C::foot_fx] = forces.ground.x();
  row[C::foot_fy] = forces.ground.y();
  row[C::slipping] = forces.slipping ? 1.0 : 0.0;
  row[C::E_kin] = world_.kinetic_energy();
  row[C::E_kin_cog] = E_kin_cog;
  row[C::E_pot] = E_pot;
  row[C::E_spring] = spring_energy;
  row[C::E_total] = E_kin_cog + E_pot + spring_energy;
  row[C::cog_ref_x] = cog_ref.x();
  row[C::cog_ref_y] = cog_ref.y();
  out_.trace.push(row.data(), row.size());
  row_due_ = false;
  if (p_.trace_dt > 0) next_row_ = static_cast<long>(std::floor(t_ / p_.trace_dt + 1e-6)) + 1;
}

StepWork LegSim::Run::step_world(const Vec2& tau, double h, const Vec2& rates0) {
  const Vec2 foot_v0 = world_.foot_velocity();
  const bool pressed = phase_ == Phase::stance || !foot_clear_;
  const double margin = pressed ? kStanceContactLayer : kContactMargin;
  touching_.clear();
  for (const FootContact& c : ground_.contacts(world_.foot_position(), margin))
    touching_.push_back({c.normal, -c.clearance, p_.mu});
  if (!touching_.empty()) normal_ = touching_.front().normal;  // the deepest
  world_.step(h, tau, touching_);
  sliding_ = world_.foot_sliding();
  const Vec2 rates1 = world_.joint_rates(), foot_v1 = world_.foot_velocity();
  return {h * tau.dot(0.5 * (rates0 + rates1)),
          h * world_.foot_force().dot(0.5 * (foot_v0 + foot_v1))};
}

void LegSim::Run::book(const StepWork& work) {
  hop_.actuator_work += work.actuator;
  hop_.contact_work += work.contact;
}

void LegSim::Run::advance(const Vec2& tau, const Vec2& rates) {
  if (phase_ == Phase::stance) {  // no touchdown to meet: nothing to repeat or compare
    book(step_world(tau, dt_, rates));
    t_ += dt_;
    ++stance_steps_;
    return;
  }
  const BodySnapshot before = world_.snapshot();
  const Vec2 foot_before = world_.foot_position();
  const StepWork work = step_world(tau, dt_, rates);
  t_ += dt_;
  // One look for both: the ground within the stance's contact layer, and whether it touches.
  const std::optional<FootContact> near =
      ground_.contact(world_.foot_position(), kStanceContactLayer);
  if (!near || near->clearance > kContactMargin) {
    book(work);
    // The foot has left the ground once it is clear of the stance's contact layer.
    if (!near) foot_clear_ = true;
    return;
  }
  if (phase_ == Phase::rising) {  // the swing foot meets the ground on its way: a scuff
    book(work);
    if (foot_clear_) ++hop_.scuffs;
    foot_clear_ = false;
    return;
  }
  meet_ground(tau, rates, before, foot_before, work);
}

void LegSim::Run::meet_ground(const Vec2& tau, const Vec2& rates, const BodySnapshot& before,
                              const Vec2& foot_before, StepWork work) {
  // Touchdown inside the step: repeat it up to the moment the foot meets the terrain (linear in
  // the clearance), so the stance starts on the surface, not inside it.
  const Vec2 foot_after = world_.foot_position();
  const double reach = p_.foot_radius + (foot_after - foot_before).norm() + 1e-12;
  const double clearance_before = ground_.nearest(foot_before, reach).clearance;
  FootContact contact = ground_.nearest(foot_after, reach);
  if (clearance_before > 0 && contact.clearance < 0) {
    const double fraction = clearance_before / (clearance_before - contact.clearance);
    world_.restore(before);  // the rates as observed again
    work = step_world(tau, fraction * dt_, rates);
    t_ += (fraction - 1) * dt_;
    contact = ground_.nearest(world_.foot_position(), reach);
  }
  book(work);
  touch_down(contact);
}

void LegSim::Run::touch_down(const FootContact& contact) {
  const LegState pre = world_.state();
  foot_ = world_.foot_position();
  const Vec2 cog = cog_position(leg_, pre.q);
  hop_.step.touchdown = event_state(t_, cog, cog_jacobian(leg_, pre.q) * pre.qd, foot_);
  std::tie(hop_.touchdown_alpha, hop_.touchdown_length) = leg_polar(cog, foot_);
  const StanceImpact pc =
      stance_.touchdown(pre, foot_, hop_.command.k.value_or(k_model_), hop_.command.dE);
  hop_.step.dl = pc.dl;
  hop_.step.loss = pc.loss;
  hop_.step.l0_stance = pc.rest;
  hop_.step.flight_time = t_ - hop_start_;
  hop_.edge_contact =
      std::isfinite(riser_distance(terrain_, foot_.x(), kEdgeReach * p_.foot_radius));
  if (const GapInterval* gap = gap_at(terrain_, foot_.x());
      gap && foot_.y() < gap_rim(terrain_, *gap))
    fail(Failure::in_gap, "the foot touched down at x = " + format_number(foot_.x()) +
                              " m, y = " + format_number(foot_.y()) + " m, inside the gap [" +
                              format_number(gap->begin) + ", " + format_number(gap->end) +
                              "] m of the terrain");
  if (std::isnan(pc.rest))
    fail(Failure::no_rest_length, "no stance rest length stores the impact loss " +
                                      format_number(pc.loss) +
                                      " J and dE = " + format_number(hop_.command.dE) +
                                      " J: the rectified knee's rest flexion would pass stretched");
  if (!(pc.rest < l_max_ - p_.reach_margin))
    fail(Failure::beyond_reach, "the stance rest length l0+ = " + format_number(pc.rest) +
                                    " m lies beyond the leg's reach " + format_number(l_max_) +
                                    " m less reach_margin = " + format_number(p_.reach_margin) +
                                    " m");
  phase_ = Phase::stance;
  phase_start_ = t_;
  stance_steps_ = 0;
  peak_normal_force_ = 0;
  shortest_leg_ = INFINITY;
  normal_ = contact.normal;
  knee_reference_ = pre.q[3];
  row_due_ = true;
}

LegSim::LegSim(const LegSimParams& params) : params_(params) {
  validate(params_);
  world_ = std::make_unique<LegWorld>(params_.leg, params_.g);
  // The reference follows the leg wherever it lands, step edges included.
  SlipicParams reference = equivalent_slipic(params_);
  reference.edge.allow_edge_contact = true;
  reference_ = std::make_unique<HybridModel>(slipic_model(reference));
  reference_data_ = reference_->make_data();
}

LegSim::~LegSim() = default;

LegSimResult LegSim::run(const Apex& start, double alpha, int steps, const Terrain& terrain) {
  StepCommand command;
  command.alpha = alpha;
  checked_command(command);  // a fixed alpha out of range is bad input, not a failed hop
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
                         const Terrain& terrain, const LegRunState* from) {
  if (steps < 1) throw InputError("steps", ">= 1", std::to_string(steps));
  if (running_)
    throw InputError("self",
                     "a simulation that is not running (a callback of its own run called it)",
                     "the running simulation");
  check_apex(start);
  // ODE's coordinates stay within those of the models (a body at 1e308 m overflows ODE).
  if (!(std::abs(start.y - terrain.height(start.x)) <= kMaxPosition))
    throw InputError("y", "within 1e6 m of the ground (the ODE leg's coordinates)",
                     format_number(start.y));
  ensure_ode_ready();  // this thread's ODE data, when another thread made the world
  const double row_dt = std::max(params_.trace_dt, params_.dt);
  // A hop lasts at most its flight horizon and a stance (a longer one ends as no_touchdown).
  const double hop =
      std::min(hop_duration_estimate(start.y, params_.l0, params_.g, params_.leg.total_mass(),
                                     stiffness_at_rest(params_.spring, params_.l0)),
               params_.flight_horizon + 1);
  check_trace_size(params_.trace_dt > 0 ? "trace_dt" : "dt", steps * (hop / row_dt + 8),
                   kLegSimColumns);
  running_ = true;
  struct Done {
    bool& running;
    ~Done() { running = false; }
  } done{running_};
  return Run(*this, command, steps, terrain).execute(start, from);
}

}  // namespace hoplab
