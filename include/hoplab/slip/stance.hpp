#pragma once
// Stance phase: the foot fixed at the contact point, the spring force along the leg (eq. 1),
//   m r'' = F(l) r / l + m (0, -g),   r = CoG - foot, l = |r|,
// integrated until an event: lift-off (l back at rest length while extending), fall (CoG at the
// contact height), reversal (vx < 0) or the stance horizon. Two integrators: Boost.Odeint's
// Runge-Kutta-Fehlberg 7(8) (the fast path) and SUNDIALS CVODE (the reference).
#include <array>
#include <functional>
#include <memory>

#include "hoplab/slip/slip_params.hpp"
#include "hoplab/slip/spring.hpp"

namespace hoplab {

using StanceState = std::array<double, 4>;  // rx, ry, vx, vy: CoG relative to the foot

struct StanceProblem {
  double m = 0.0, g = 0.0;
  LegSpring spring = LegSpring::linear(0, 0);
  StanceState start{};   // at touchdown (t = 0)
  double horizon = 0.0;  // s, longest stance before no_liftoff
  double rtol = 0.0, atol = 0.0;
};

enum class StanceEnd { liftoff, fall, reversal, horizon, diverged };

struct StanceOutcome {
  StanceEnd end = StanceEnd::diverged;
  double t = 0.0;  // s since touchdown
  StanceState state{};
};

// Optional sampling: emit(t, state) at t = first + j dt (j = 0, 1, ...) before the end event.
struct StanceSampling {
  double first = 0.0;
  double dt = 0.0;
  std::function<void(double, const StanceState&)> emit;
};

class StanceIntegrator {
 public:
  virtual ~StanceIntegrator() = default;
  virtual StanceOutcome integrate(const StanceProblem& problem,
                                  const StanceSampling* sampling = nullptr) = 0;
};

std::unique_ptr<StanceIntegrator> make_stance_integrator(StanceIntegratorKind kind);

// Right-hand side of eq. 1 in foot-relative coordinates.
inline void stance_rhs(const StanceProblem& p, const StanceState& s, StanceState& ds) {
  double l = std::sqrt(s[0] * s[0] + s[1] * s[1]);
  double f = p.spring.force(l) / (p.m * l);
  ds[0] = s[2];
  ds[1] = s[3];
  ds[2] = f * s[0];
  ds[3] = f * s[1] - p.g;
}

}  // namespace hoplab
