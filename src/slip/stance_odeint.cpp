// Fast stance path: Boost.Odeint's Runge-Kutta-Fehlberg 7(8) on std::array with step-size
// control. Events are detected at accepted steps and located by Newton iterations on single
// RK78 steps from the last accepted state (no interpolant), so event times and states are as
// accurate as the integration; trajectory samples are single steps to each sample time too.
// Measured here: at the accuracy of the tests it needs about a quarter of the work of the
// dense-output Dormand-Prince 5(4), whose tolerance must be ~30x tighter for 1e-12 s events.
#include <boost/numeric/odeint.hpp>
#include <cmath>

#include "hoplab/slip/stance.hpp"
#include "stance_events.hpp"

namespace hoplab {
std::unique_ptr<StanceIntegrator> make_cvode_stance();

namespace {
namespace odeint = boost::numeric::odeint;
using Rkf78 = odeint::runge_kutta_fehlberg78<StanceState>;
using Controlled = odeint::controlled_runge_kutta<Rkf78>;
using ErrorChecker =
    odeint::default_error_checker<double, odeint::array_algebra, odeint::default_operations>;

struct Rhs {
  const StanceProblem* p;
  void operator()(const StanceState& s, StanceState& ds, double) const { stance_rhs(*p, s, ds); }
};

class OdeintStance final : public StanceIntegrator {
 public:
  StanceOutcome integrate(const StanceProblem& p, const StanceSampling* sampling) override {
    for (StanceEnd e : stance_events::all)
      if (stance_events::at_start(e, p)) return {e, 0.0, p.start};

    const Rhs rhs{&p};
// GCC sees the stepper's scratch arrays copied before first use (a false positive in Boost).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
    Controlled controlled{ErrorChecker(p.atol, p.rtol)};
#pragma GCC diagnostic pop
    double half_period = M_PI / std::sqrt(p.spring.stiffness_at_rest() / p.m);
    double t = 0.0, dt = 1e-2 * half_period;
    StanceState x = p.start;
    double next_sample = sampling ? sampling->first : INFINITY;
    int sample_index = 0;
    int rejections = 0;
    while (true) {
      const StanceState previous = x;
      const double t_previous = t;
      if (controlled.try_step(rhs, x, t, dt) != odeint::success) {
        if (++rejections > 1000) return {StanceEnd::diverged, t, x};
        continue;
      }
      if (!stance_events::finite(x)) return {StanceEnd::diverged, t_previous, previous};

      StanceEnd end = StanceEnd::horizon;
      double t_end = std::min(t, p.horizon);
      StanceState x_end = x;
      for (StanceEnd e : stance_events::all) {
        if (!stance_events::crossed(e, stance_events::value(e, p, x))) continue;
        StanceState at;
        double t_event = locate(p, e, t_previous, previous, t, x, at);
        if (t_event < t_end || end == StanceEnd::horizon) end = e, t_end = t_event, x_end = at;
      }
      if (end == StanceEnd::horizon && t >= p.horizon)
        x_end = single_step(p, previous, t_previous, p.horizon);
      while (next_sample < t_end) {
        sampling->emit(next_sample, single_step(p, previous, t_previous, next_sample));
        next_sample = sampling->first + ++sample_index * sampling->dt;
      }
      if (end != StanceEnd::horizon || t >= p.horizon) return {end, t_end, x_end};
    }
  }

 private:
  static StanceState single_step(const StanceProblem& p, const StanceState& x0, double t0,
                                 double t) {
    if (t <= t0) return x0;
    StanceState out;
    Rkf78().do_step(Rhs{&p}, x0, t0, out, t - t0);
    return out;
  }

  // Newton on the event function along single steps from (t0, x0); the secant through the
  // step's end values starts it.
  static double locate(const StanceProblem& p, StanceEnd e, double t0, const StanceState& x0,
                       double t1, const StanceState& x1, StanceState& at) {
    double v0 = stance_events::value(e, p, x0), v1 = stance_events::value(e, p, x1);
    double t = v1 != v0 ? t0 + (t1 - t0) * v0 / (v0 - v1) : t1;
    t = std::clamp(t, t0, t1);
    at = single_step(p, x0, t0, t);
    for (int iteration = 0; iteration < 8; ++iteration) {
      double correction = -stance_events::value(e, p, at) / stance_events::rate(e, p, at);
      if (!std::isfinite(correction)) break;
      if (std::abs(correction) < 1e-9 && t + correction >= t0 && t + correction <= t1) {
        // A first-order update is exact to O(correction^2) here; no further RK step needed.
        StanceState d;
        stance_rhs(p, at, d);
        for (int i = 0; i < 4; ++i) at[i] += correction * d[i];
        return t + correction;
      }
      double next = std::clamp(t + correction, t0, t1);
      if (next == t) break;
      t = next;
      at = single_step(p, x0, t0, t);
    }
    return t;
  }
};
}  // namespace

std::unique_ptr<StanceIntegrator> make_stance_integrator(StanceIntegratorKind kind) {
  if (kind == StanceIntegratorKind::cvode) return make_cvode_stance();
  return std::make_unique<OdeintStance>();
}

}  // namespace hoplab
