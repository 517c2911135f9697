#include "hoplab/sim/leg_world.hpp"

#include <ode/ode.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "hoplab/sim/ode_init.hpp"

namespace hoplab {
namespace {

// ODE needs a positive definite inertia tensor; a segment whose inertia about its CoM is 0 (a
// point mass, allowed by LegParams) gets this instead (kg m^2).
constexpr double kSmallestInertia = 1e-9;
constexpr double kConstraintForceMixing = 1e-10;  // ODE's double-precision default
// The friction bound's fixed point: its relative tolerance, and the most passes of a step.
constexpr double kFrictionTolerance = 1e-8;
constexpr int kFrictionPasses = 40;

Vec2 direction(double a) {
  return {std::sin(a), -std::cos(a)};  // e(a), down the segment
}
Vec2 direction_rate(double a) {
  return {std::cos(a), std::sin(a)};  // de/da
}
// Rotation angle about +z of a body whose rotation is planar.
double planar_angle(dBodyID body) {
  const dReal* R = dBodyGetRotation(body);
  return std::atan2(R[4], R[0]);
}

struct DestroyWorld {
  void operator()(dWorldID world) const { dWorldDestroy(world); }  // with its bodies and joints
};
struct FreeThreading {
  void operator()(dThreadingImplementationID threading) const {
    dThreadingFreeImplementation(threading);
  }
};

}  // namespace

struct LegWorld::Impl {
  LegParams leg;
  // Each world steps with its own (single-threaded) threading implementation: ODE's default one
  // is global, and two worlds stepping at once on two threads through it abort the process.
  // Freed after the world (members go in reverse order).
  std::unique_ptr<dxThreadingImplementation, FreeThreading> threading;
  std::unique_ptr<dxWorld, DestroyWorld> world_handle;
  dWorldID world = nullptr;
  dBodyID body, thigh, shank;
  std::array<double, 3> mass, inertia_z;  // body, thigh, shank
  dJointID hip, knee, attitude;
  dJointGroupID contacts = nullptr;  // the step's foot contact, emptied after each step
  bool sliding = false;
  // N, the last contact step's largest normal force: the next one's first friction bounds.
  double normal_force = 0;
  std::vector<dJointFeedback> feedback;  // one per contact of the step
  std::vector<Vec2> forces;              // the last step's contact forces
  Vec2 total_force = Vec2::Zero();

  void touch(const GroundContact& ground, double friction_bound, dJointFeedback& feedback);
  void world_step(double dt, const Vec2& tau);

  dBodyID make_body(int index, double m, double inertia) {
    dBodyID b = dBodyCreate(world);
    dMass mass_props;
    const double I = std::max(inertia, kSmallestInertia);
    dMassSetParameters(&mass_props, m, 0, 0, 0, I, I, I, 0, 0, 0);
    dBodySetMass(b, &mass_props);
    mass[index] = m;
    inertia_z[index] = I;
    return b;
  }

  static void place(dBodyID b, const Vec2& p, const Vec2& v, double angle, double rate) {
    dMatrix3 R;
    dRFromAxisAndAngle(R, 0, 0, 1, angle);
    dBodySetPosition(b, p.x(), p.y(), 0);
    dBodySetRotation(b, R);
    dBodySetLinearVel(b, v.x(), v.y(), 0);
    dBodySetAngularVel(b, 0, 0, rate);
  }
};

LegWorld::LegWorld(const LegParams& leg, double g) : impl_(std::make_unique<Impl>()) {
  ensure_ode_ready();
  Impl& w = *impl_;
  w.leg = leg;
  w.threading.reset(dThreadingAllocateSelfThreadedImplementation());
  if (!w.threading)
    throw std::runtime_error("ODE: dThreadingAllocateSelfThreadedImplementation failed");
  w.world_handle.reset(dWorldCreate());
  w.world = w.world_handle.get();
  dWorldSetStepThreadingImplementation(
      w.world, dThreadingImplementationGetFunctions(w.threading.get()), w.threading.get());
  dWorldSetGravity(w.world, 0, -g, 0);
  dWorldSetERP(w.world, 0.2);
  dWorldSetCFM(w.world, kConstraintForceMixing);
  // The main body's pitch is fixed, so its own inertia never enters the planar dynamics.
  w.body = w.make_body(0, leg.body_mass, 0.01 * leg.body_mass);
  w.thigh = w.make_body(1, leg.thigh.mass, leg.thigh.inertia);
  w.shank = w.make_body(2, leg.shank.mass, leg.shank.inertia);

  // Joints are made in the stretched, hanging posture q = 0, then the bodies are moved.
  w.place(w.body, Vec2(0, 0), Vec2::Zero(), 0, 0);
  w.place(w.thigh, Vec2(0, -leg.thigh.com), Vec2::Zero(), 0, 0);
  w.place(w.shank, Vec2(0, -leg.thigh.length - leg.shank.com), Vec2::Zero(), 0, 0);
  w.hip = dJointCreateHinge(w.world, nullptr);
  dJointAttach(w.hip, w.thigh, w.body);  // body 1 is the distal body: + torque turns it CCW
  dJointSetHingeAnchor(w.hip, 0, 0, 0);
  dJointSetHingeAxis(w.hip, 0, 0, 1);
  w.knee = dJointCreateHinge(w.world, nullptr);
  dJointAttach(w.knee, w.shank, w.thigh);
  dJointSetHingeAnchor(w.knee, 0, -leg.thigh.length, 0);
  dJointSetHingeAxis(w.knee, 0, 0, 1);
  w.contacts = dJointGroupCreate(0);
  w.attitude = dJointCreateAMotor(w.world, nullptr);
  dJointAttach(w.attitude, w.body, nullptr);
  dJointSetAMotorMode(w.attitude, dAMotorUser);
  dJointSetAMotorNumAxes(w.attitude, 3);
  dJointSetAMotorAxis(w.attitude, 0, 0, 1, 0, 0);
  dJointSetAMotorAxis(w.attitude, 1, 0, 0, 1, 0);
  dJointSetAMotorAxis(w.attitude, 2, 0, 0, 0, 1);
  for (int param : {dParamFMax, dParamFMax2, dParamFMax3})
    dJointSetAMotorParam(w.attitude, param, dInfinity);  // zero rate, unbounded torque
}

LegWorld::~LegWorld() {
  dJointGroupDestroy(impl_->contacts);
}

void LegWorld::set_state(const Vec4& q, const Vec4& qd) {
  Impl& w = *impl_;
  dJointGroupEmpty(w.contacts);
  w.sliding = false;
  w.normal_force = 0;
  w.forces.clear();
  w.total_force.setZero();
  const double a1 = q[2], a2 = q[2] + q[3], w1 = qd[2], w2 = qd[2] + qd[3];
  const Vec2 hip = q.head<2>(), hip_v = qd.head<2>();
  const Vec2 knee = hip + w.leg.thigh.length * direction(a1);
  const Vec2 knee_v = hip_v + w.leg.thigh.length * w1 * direction_rate(a1);
  w.place(w.body, hip, hip_v, 0, 0);
  w.place(w.thigh, hip + w.leg.thigh.com * direction(a1),
          hip_v + w.leg.thigh.com * w1 * direction_rate(a1), a1, w1);
  w.place(w.shank, knee + w.leg.shank.com * direction(a2),
          knee_v + w.leg.shank.com * w2 * direction_rate(a2), a2, w2);
}

LegState LegWorld::state() const {
  const Impl& w = *impl_;
  const dReal* p = dBodyGetPosition(w.body);
  const dReal* v = dBodyGetLinearVel(w.body);
  const double a1 = planar_angle(w.thigh), a2 = planar_angle(w.shank);
  const double w1 = dBodyGetAngularVel(w.thigh)[2], w2 = dBodyGetAngularVel(w.shank)[2];
  LegState s;
  s.q << p[0], p[1], a1, std::remainder(a2 - a1, 2 * M_PI);
  s.qd << v[0], v[1], w1, w2 - w1;
  return s;
}

Vec2 LegWorld::joint_rates() const {
  const double w1 = dBodyGetAngularVel(impl_->thigh)[2], w2 = dBodyGetAngularVel(impl_->shank)[2];
  return {w1, w2 - w1};
}

Vec2 LegWorld::cog_position() const {
  const Impl& w = *impl_;
  const dBodyID bodies[3] = {w.body, w.thigh, w.shank};
  Vec2 sum = Vec2::Zero();
  for (int i = 0; i < 3; ++i) {
    const dReal* p = dBodyGetPosition(bodies[i]);
    sum += w.mass[i] * Vec2(p[0], p[1]);
  }
  return sum / (w.mass[0] + w.mass[1] + w.mass[2]);
}

Vec2 LegWorld::cog_velocity() const {
  const Impl& w = *impl_;
  const dBodyID bodies[3] = {w.body, w.thigh, w.shank};
  Vec2 sum = Vec2::Zero();
  for (int i = 0; i < 3; ++i) {
    const dReal* v = dBodyGetLinearVel(bodies[i]);
    sum += w.mass[i] * Vec2(v[0], v[1]);
  }
  return sum / (w.mass[0] + w.mass[1] + w.mass[2]);
}

Vec2 LegWorld::foot_position() const {
  dVector3 p;
  dBodyGetRelPointPos(impl_->shank, 0, -(impl_->leg.shank.length - impl_->leg.shank.com), 0, p);
  return {p[0], p[1]};
}

Vec2 LegWorld::foot_velocity() const {
  dVector3 v;
  dBodyGetRelPointVel(impl_->shank, 0, -(impl_->leg.shank.length - impl_->leg.shank.com), 0, v);
  return {v[0], v[1]};
}

double LegWorld::kinetic_energy() const {
  const Impl& w = *impl_;
  double T = 0;
  const dBodyID bodies[3] = {w.body, w.thigh, w.shank};
  for (int i = 0; i < 3; ++i) {
    const dReal* v = dBodyGetLinearVel(bodies[i]);
    const dReal* omega = dBodyGetAngularVel(bodies[i]);
    T += 0.5 * w.mass[i] * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) +
         0.5 * w.inertia_z[i] * omega[2] * omega[2];
  }
  return T;
}

void LegWorld::Impl::world_step(double dt, const Vec2& tau) {
  dJointAddHingeTorque(hip, tau[0]);
  dJointAddHingeTorque(knee, tau[1]);
  dWorldStep(world, dt);
  dJointGroupEmpty(contacts);
  forces.clear();
  total_force.setZero();
  for (const dJointFeedback& f : feedback) {
    forces.emplace_back(f.f1[0], f.f1[1]);
    total_force += forces.back();
  }
  // Pitch correction: the angular motor keeps the body's rate at zero; rounding is removed here.
  const dQuaternion identity = {1, 0, 0, 0};
  dBodySetQuaternion(body, identity);
  dBodySetAngularVel(body, 0, 0, 0);
}

namespace {

// The friction bound b of one contact: the step with bound b must have its friction force
// strictly inside b and within mu F_n (sticking), or on b with b = mu F_n (sliding). Where it
// slides, g(b) = mu F_n(b) - b >= 0 at b = 0; the root is bracketed and then found by regula
// falsi with bisection as a safeguard.
struct FrictionBound {
  double b = 0, lo = 0, g_lo = INFINITY, hi = INFINITY, g_hi = 0;

  // The step's forces at bound b: true when consistent; else b becomes the next try.
  bool update(double F_n, double F_t, double mu) {
    // A step that went numerically wrong is not iterated (the run's checks end it as diverged).
    if (!std::isfinite(F_n) || !std::isfinite(F_t)) return true;
    const double coulomb = mu * F_n, slack = kFrictionTolerance * (coulomb + 1e-9);
    const bool at_bound = F_t >= b - slack;
    if (at_bound ? std::abs(coulomb - b) <= slack : F_t <= coulomb + slack) return true;
    const double g = coulomb - b;  // sticking beyond the cone: b is above the root too
    if (at_bound && g > 0) {
      lo = b;
      g_lo = g;
    } else {
      hi = b;
      g_hi = at_bound ? g : std::min(g, -slack);
    }
    if (std::isinf(hi)) {
      b = 1.25 * std::max(coulomb, b) + 1e-9;  // overshoot, to bracket the root
    } else {
      const double secant = lo - g_lo * (hi - lo) / (g_hi - g_lo);
      b = secant > lo && secant < hi ? secant : 0.5 * (lo + hi);
    }
    return false;
  }
};

}  // namespace

void LegWorld::step(double dt, const Vec2& tau, const std::vector<GroundContact>& ground) {
  Impl& w = *impl_;
  w.sliding = false;
  w.feedback.assign(ground.size(), dJointFeedback{});
  if (ground.empty()) {
    w.world_step(dt, tau);
    return;
  }
  const BodySnapshot before = snapshot();
  std::vector<FrictionBound> bounds(ground.size());
  for (FrictionBound& f : bounds) f.b = ground[0].mu * w.normal_force;  // last step's
  for (int pass = 1;; ++pass) {
    for (std::size_t i = 0; i < ground.size(); ++i) w.touch(ground[i], bounds[i].b, w.feedback[i]);
    w.world_step(dt, tau);
    bool consistent = true;
    w.sliding = false;
    w.normal_force = 0;
    for (std::size_t i = 0; i < ground.size(); ++i) {
      const Vec2& F = w.forces[i];
      const Vec2& n = ground[i].normal;
      const double F_n = std::max(F.dot(n), 0.0), F_t = (F - F.dot(n) * n).norm();
      w.sliding = w.sliding || (F_n > 0 && F_t >= bounds[i].b * (1 - kFrictionTolerance));
      w.normal_force = std::max(w.normal_force, F_n);
      consistent = bounds[i].update(F_n, F_t, ground[i].mu) && consistent;
    }
    if (consistent || pass == kFrictionPasses) return;
    restore(before);
  }
}

BodySnapshot LegWorld::snapshot() const {
  BodySnapshot snap;
  const dBodyID bodies[3] = {impl_->body, impl_->thigh, impl_->shank};
  for (int i = 0; i < 3; ++i) {
    double* out = snap.values[i];
    std::copy_n(dBodyGetPosition(bodies[i]), 3, out);
    std::copy_n(dBodyGetQuaternion(bodies[i]), 4, out + 3);
    std::copy_n(dBodyGetLinearVel(bodies[i]), 3, out + 7);
    std::copy_n(dBodyGetAngularVel(bodies[i]), 3, out + 10);
  }
  return snap;
}

void LegWorld::restore(const BodySnapshot& snap) {
  const dBodyID bodies[3] = {impl_->body, impl_->thigh, impl_->shank};
  for (int i = 0; i < 3; ++i) {
    const double* in = snap.values[i];
    dBodySetPosition(bodies[i], in[0], in[1], in[2]);
    dBodySetQuaternion(bodies[i], in + 3);
    dBodySetLinearVel(bodies[i], in[7], in[8], in[9]);
    dBodySetAngularVel(bodies[i], in[10], in[11], in[12]);
  }
}

BodySnapshot LegWorld::moved(const BodySnapshot& snapshot, const Vec2& shift, double dvx) {
  BodySnapshot out = snapshot;
  for (double* body : out.values) {
    body[0] += shift.x();
    body[1] += shift.y();
    body[7] += dvx;
  }
  return out;
}

void LegWorld::Impl::touch(const GroundContact& ground, double friction_bound,
                           dJointFeedback& joint_feedback) {
  const Vec2& normal = ground.normal;
  dContact contact{};
  contact.surface.mode = dContactFDir1;  // dContactApprox0: mu is the friction force's bound
  contact.surface.mu = friction_bound;
  contact.surface.bounce = 0;
  dVector3 foot;
  dBodyGetRelPointPos(shank, 0, -(leg.shank.length - leg.shank.com), 0, foot);
  contact.geom.pos[0] = foot[0];
  contact.geom.pos[1] = foot[1];
  contact.geom.normal[0] = normal.x();  // out of the ground, towards the shank (body 1)
  contact.geom.normal[1] = normal.y();
  contact.geom.depth = std::max(ground.depth, 0.0);
  contact.fdir1[0] = -normal.y();  // along the surface, in the plane
  contact.fdir1[1] = normal.x();
  dJointID joint = dJointCreateContact(world, contacts, &contact);
  dJointAttach(joint, shank, nullptr);
  joint_feedback = dJointFeedback{};
  dJointSetFeedback(joint, &joint_feedback);
}

bool LegWorld::foot_sliding() const {
  return impl_->sliding;
}

Vec2 LegWorld::foot_force() const {
  return impl_->total_force;
}

}  // namespace hoplab
