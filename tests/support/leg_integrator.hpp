#pragma once
// A reference for the tests: CVODE integration of the analytic leg dynamics (leg/dynamics.hpp),
// state [q; qd]: flight (F_s = 0) or stance (foot held by the contact condition of eq. 3), with
// joint torques from a law tau(t, q, qd) or none (unforced). The workspace owns the CVODE memory.
#include <functional>
#include <memory>

#include "hoplab/leg/params.hpp"

namespace hoplab {

enum class LegPhase { flight, stance };

struct LegIntegratorOptions {
  double rtol = 1e-11;
  double atol = 1e-12;
  bool bdf = false;          // CV_ADAMS (non-stiff mechanics) unless set
  long max_steps = 1000000;  // per advance_to call
};

class LegIntegrator {
 public:
  using TorqueLaw = std::function<Vec2(double t, const Vec4& q, const Vec4& qd)>;

  LegIntegrator(const LegParams& params, double g, LegIntegratorOptions options = {});
  ~LegIntegrator();
  LegIntegrator(LegIntegrator&&) noexcept;
  LegIntegrator& operator=(LegIntegrator&&) noexcept;

  // Starts a phase at time t with state (q, qd); an empty torque law means tau = 0. In stance
  // the foot must be at rest (J_s qd = 0); the integrator holds it by eq. 3 and does not check.
  void reset(LegPhase phase, double t, const Vec4& q, const Vec4& qd, TorqueLaw torque = {});
  // Integrates to t_out (>= time()). Throws std::runtime_error when CVODE fails, and rethrows
  // what the torque law threw.
  void advance_to(double t_out);

  double time() const;
  const Vec4& q() const;
  const Vec4& qd() const;
  LegPhase phase() const;
  long steps() const;  // CVODE steps since reset

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hoplab
