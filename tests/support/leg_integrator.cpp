#include "support/leg_integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <exception>
#include <stdexcept>
#include <string>
#include <utility>

#include "hoplab/core/errors.hpp"
#include "hoplab/leg/dynamics.hpp"

namespace hoplab {

struct LegIntegrator::Impl {
  LegParams params;
  double g;
  LegIntegratorOptions options;
  LegPhase phase = LegPhase::flight;
  TorqueLaw torque;
  std::exception_ptr torque_error;
  double t = 0.0;
  Vec4 q = Vec4::Zero(), qd = Vec4::Zero();

  SUNContext context = nullptr;
  N_Vector state = nullptr;
  SUNMatrix jacobian = nullptr;
  SUNLinearSolver solver = nullptr;
  void* cvode = nullptr;

  Impl(const LegParams& p, double gravity, LegIntegratorOptions o)
      : params(p), g(gravity), options(o) {}
  ~Impl() {
    if (cvode) CVodeFree(&cvode);
    if (solver) SUNLinSolFree(solver);
    if (jacobian) SUNMatDestroy(jacobian);
    if (state) N_VDestroy(state);
    if (context) SUNContext_Free(&context);
  }

  // d/dt [q; qd] = [qd; qdd]. Exceptions must not cross CVODE's C frames: keep and report -1.
  static int rhs(double t, N_Vector y, N_Vector ydot, void* user_data) {
    auto* self = static_cast<Impl*>(user_data);
    const double* in = N_VGetArrayPointer(y);
    double* out = N_VGetArrayPointer(ydot);
    const Eigen::Map<const Vec4> q(in), qd(in + 4);
    try {
      const Vec2 tau = self->torque ? self->torque(t, q, qd) : Vec2::Zero();
      const Vec4 qdd = self->phase == LegPhase::stance
                           ? stance_dynamics(self->params, q, qd, tau, self->g).qdd
                           : flight_dynamics(self->params, q, qd, tau, self->g);
      Eigen::Map<Vec4> q_rate(out), qd_rate(out + 4);
      q_rate = qd;
      qd_rate = qdd;
    } catch (...) {
      self->torque_error = std::current_exception();
      return -1;
    }
    return 0;
  }

  void check(int flag, const char* call) const {
    if (flag < 0)
      throw std::runtime_error(std::string("leg integrator: ") + call + " failed (" +
                               CVodeGetReturnFlagName(flag) + ")");
  }

  void create(double t0) {
    if (SUNContext_Create(nullptr, &context) != 0)
      throw std::runtime_error("leg integrator: SUNContext_Create failed");
    state = N_VNew_Serial(8, context);
    jacobian = SUNDenseMatrix(8, 8, context);
    cvode = CVodeCreate(options.bdf ? CV_BDF : CV_ADAMS, context);
    if (!state || !jacobian || !cvode)
      throw std::runtime_error("leg integrator: out of memory creating CVODE");
    solver = SUNLinSol_Dense(state, jacobian, context);
    if (!solver) throw std::runtime_error("leg integrator: SUNLinSol_Dense failed");
    check(CVodeInit(cvode, rhs, t0, state), "CVodeInit");
    check(CVodeSStolerances(cvode, options.rtol, options.atol), "CVodeSStolerances");
    check(CVodeSetLinearSolver(cvode, solver, jacobian), "CVodeSetLinearSolver");
    check(CVodeSetUserData(cvode, this), "CVodeSetUserData");
    check(CVodeSetMaxNumSteps(cvode, options.max_steps), "CVodeSetMaxNumSteps");
  }
};

LegIntegrator::LegIntegrator(const LegParams& params, double g, LegIntegratorOptions options) {
  validate(params);
  require_positive("rtol", options.rtol);
  require_positive("atol", options.atol);
  require_positive("max_steps", static_cast<double>(options.max_steps));
  require_finite("g", g);
  impl_ = std::make_unique<Impl>(params, g, options);
}

LegIntegrator::~LegIntegrator() = default;
LegIntegrator::LegIntegrator(LegIntegrator&&) noexcept = default;
LegIntegrator& LegIntegrator::operator=(LegIntegrator&&) noexcept = default;

void LegIntegrator::reset(LegPhase phase, double t, const Vec4& q, const Vec4& qd,
                          TorqueLaw torque) {
  Impl& s = *impl_;
  s.phase = phase;
  s.torque = std::move(torque);
  s.torque_error = nullptr;
  s.t = t;
  s.q = q;
  s.qd = qd;
  if (!s.cvode) s.create(t);
  double* y = N_VGetArrayPointer(s.state);
  Eigen::Map<Vec4> y_q(y), y_qd(y + 4);
  y_q = q;
  y_qd = qd;
  s.check(CVodeReInit(s.cvode, t, s.state), "CVodeReInit");
}

void LegIntegrator::advance_to(double t_out) {
  Impl& s = *impl_;
  if (!s.cvode) throw std::logic_error("leg integrator: advance_to before reset");
  if (!(t_out >= s.t))
    throw InputError("t_out", ">= the current time " + format_number(s.t), format_number(t_out));
  if (t_out == s.t) return;
  double t_reached = s.t;
  const int flag = CVode(s.cvode, t_out, s.state, &t_reached, CV_NORMAL);
  if (s.torque_error) std::rethrow_exception(std::exchange(s.torque_error, nullptr));
  s.check(flag, "CVode");
  const double* y = N_VGetArrayPointer(s.state);
  s.t = t_reached;
  s.q = Eigen::Map<const Vec4>(y);
  s.qd = Eigen::Map<const Vec4>(y + 4);
}

double LegIntegrator::time() const {
  return impl_->t;
}
const Vec4& LegIntegrator::q() const {
  return impl_->q;
}
const Vec4& LegIntegrator::qd() const {
  return impl_->qd;
}
LegPhase LegIntegrator::phase() const {
  return impl_->phase;
}

long LegIntegrator::steps() const {
  long steps = 0;
  if (impl_->cvode) CVodeGetNumSteps(impl_->cvode, &steps);
  return steps;
}

}  // namespace hoplab
