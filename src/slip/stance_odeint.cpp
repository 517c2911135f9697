// Fast stance path: Boost.Odeint dense-output Dormand-Prince 5(4) on std::array, events located
// on the dense output (TOMS 748) and then refined by Newton iterations on single RK steps from
// the last accepted state, so an event is as accurate as the integration itself.
#include <boost/math/tools/roots.hpp>
#include <boost/numeric/odeint.hpp>
#include <cmath>

#include "hoplab/slip/stance.hpp"
#include "stance_events.hpp"

namespace hoplab {
std::unique_ptr<StanceIntegrator> make_cvode_stance();

namespace {
namespace odeint = boost::numeric::odeint;
using Dopri5 = odeint::runge_kutta_dopri5<StanceState>;

struct Rhs {
  const StanceProblem* p;
  void operator()(const StanceState& s, StanceState& ds, double) const { stance_rhs(*p, s, ds); }
};

class OdeintStance final : public StanceIntegrator {
 public:
  StanceOutcome integrate(const StanceProblem& p, const StanceSampling* sampling) override {
    for (StanceEnd e : stance_events::all)
      if (stance_events::at_start(e, p)) return {e, 0.0, p.start};

    Rhs rhs{&p};
    auto dense = odeint::make_dense_output(p.atol, p.rtol, Dopri5());
    double half_period = M_PI / std::sqrt(p.spring.stiffness_at_rest() / p.m);
    dense.initialize(p.start, 0.0, 1e-3 * half_period);
    double next_sample = sampling ? sampling->first : INFINITY;
    int sample_index = 0;
    StanceState x;
    while (true) {
      auto [t0, t1] = dense.do_step(rhs);
      const StanceState& x1 = dense.current_state();
      if (!stance_events::finite(x1)) return {StanceEnd::diverged, t0, dense.previous_state()};

      StanceEnd end = StanceEnd::horizon;
      double t_end = p.horizon;
      for (StanceEnd e : stance_events::all) {
        if (!stance_events::crossed(e, stance_events::value(e, p, x1))) continue;
        double t = locate_on_dense_output(dense, e, p, t0, t1);
        if (t < t_end) end = e, t_end = t;
      }
      while (next_sample < std::min(t1, t_end)) {
        dense.calc_state(next_sample, x);
        sampling->emit(next_sample, x);
        next_sample = sampling->first + ++sample_index * sampling->dt;
      }
      if (end != StanceEnd::horizon) return refine(p, end, t0, dense.previous_state(), t_end, t1);
      if (t1 >= p.horizon) {
        dense.calc_state(p.horizon, x);
        return {StanceEnd::horizon, p.horizon, x};
      }
    }
  }

  std::unique_ptr<StanceIntegrator> clone() const override {
    return std::make_unique<OdeintStance>();
  }

 private:
  template <class Dense>
  static double locate_on_dense_output(Dense& dense, StanceEnd e, const StanceProblem& p, double t0,
                                       double t1) {
    StanceState x;
    auto f = [&](double t) {
      dense.calc_state(t, x);
      return stance_events::value(e, p, x);
    };
    double f0 = stance_events::value(e, p, dense.previous_state());
    double f1 = stance_events::value(e, p, dense.current_state());
    if (stance_events::crossed(e, f0) || f0 == 0) return t0;
    boost::uintmax_t iterations = 60;
    auto bracket = boost::math::tools::toms748_solve(
        f, t0, t1, f0, f1, boost::math::tools::eps_tolerance<double>(40), iterations);
    return 0.5 * (bracket.first + bracket.second);
  }

  // Newton on the event function along single Dormand-Prince steps from (t0, x0).
  static StanceOutcome refine(const StanceProblem& p, StanceEnd e, double t0, const StanceState& x0,
                              double t, double t1) {
    Rhs rhs{&p};
    Dopri5 stepper;
    StanceState dx0, x, dx;
    rhs(x0, dx0, t0);
    auto state_at = [&](double time) {
      if (time <= t0) return x0;
      stepper.do_step(rhs, x0, dx0, t0, x, dx, time - t0);
      return x;
    };
    StanceState s = state_at(t);
    for (int iteration = 0; iteration < 4; ++iteration) {
      double correction = -stance_events::value(e, p, s) / stance_events::rate(e, p, s);
      if (!std::isfinite(correction)) break;
      t = std::clamp(t + correction, t0, t1);
      s = state_at(t);
      if (std::abs(correction) < 1e-15) break;
    }
    return {e, t, s};
  }
};
}  // namespace

std::unique_ptr<StanceIntegrator> make_stance_integrator(StanceIntegratorKind kind) {
  if (kind == StanceIntegratorKind::cvode) return make_cvode_stance();
  return std::make_unique<OdeintStance>();
}

}  // namespace hoplab
