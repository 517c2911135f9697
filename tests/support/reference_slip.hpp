#pragma once
// An independent SLIP step for the tests: Bulirsch-Stoer at 1e-13 with its own event bisection
// (each probe integrated afresh from the last accepted state), flat ground at y = 0, optionally
// carrying the variational equation d(state)/d(y0) along the energy level for the slope of the apex
// map.
#include <array>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <functional>

namespace hoplab::reference {

struct Leg {
  double m, g, l0;
  std::function<double(double)> force;   // compressive positive
  std::function<double(double)> dforce;  // dF/dl (variational equation only)
};

struct Step {
  bool ok = false;
  double t_touchdown = 0, t_liftoff = 0;  // since the start apex
  double y = 0, vx = 0, x = 0;            // next apex
  double liftoff_energy = 0;              // kinetic + potential at lift-off
  double slope = 0;                       // dy_{i+1}/dy_i at constant energy (variational)
};

using State8 = std::array<double, 8>;  // rx, ry, vx, vy and their derivatives by y0

inline Step step(const Leg& leg, double y0, double vx0, double alpha, bool variational = false) {
  namespace ode = boost::numeric::odeint;
  const double g = leg.g, l0 = leg.l0;
  Step out;
  double y_td = l0 * std::cos(alpha);  // foot on the ground at touchdown
  if (y0 <= y_td) return out;
  out.t_touchdown = std::sqrt(2 * (y0 - y_td) / g);
  double vy_td = -g * out.t_touchdown;
  State8 s{-l0 * std::sin(alpha), y_td, vx0, vy_td, 0, 0, -g / vx0, g / vy_td};

  auto rhs = [&](const State8& x, State8& dx, double) {
    double l = std::hypot(x[0], x[1]);
    double F = leg.force(l), f = F / (leg.m * l);
    dx[0] = x[2];
    dx[1] = x[3];
    dx[2] = f * x[0];
    dx[3] = f * x[1] - g;
    dx[4] = x[6];
    dx[5] = x[7];
    if (variational) {  // d(f r)/dr = f I + f'(l) r r^T / l, f' = (F' l - F) / (m l^2)
      double df = (leg.dforce(l) * l - F) / (leg.m * l * l);
      double rdot = (x[0] * x[4] + x[1] * x[5]) / l;
      dx[6] = f * x[4] + df * rdot * x[0];
      dx[7] = f * x[5] + df * rdot * x[1];
    } else {
      dx[6] = dx[7] = 0;
    }
  };
  auto excess = [&](const State8& x) { return std::hypot(x[0], x[1]) - l0; };

  ode::bulirsch_stoer<State8> controlled(1e-13, 1e-13);
  auto integrate_from = [&](const State8& from, double duration) {
    State8 x = from;
    ode::bulirsch_stoer<State8> fresh(1e-13, 1e-13);
    ode::integrate_adaptive(fresh, rhs, x, 0.0, duration, duration);
    return x;
  };
  double t = 0, dt = 1e-5;
  while (true) {
    State8 previous = s;
    double t_previous = t;
    if (controlled.try_step(rhs, s, t, dt) != ode::success) continue;
    if (s[1] <= 0 || t > 10) return out;  // fall or no lift-off
    if (excess(s) <= 0) continue;
    // Bisection on the step length from the last accepted state.
    double inside = 0, outside = t - t_previous;
    for (int i = 0; i < 200 && outside - inside > 0; ++i) {
      double mid = 0.5 * (inside + outside);
      if (mid == inside || mid == outside) break;
      (excess(integrate_from(previous, mid)) < 0 ? inside : outside) = mid;
    }
    s = integrate_from(previous, outside);
    t = t_previous + outside;
    break;
  }
  out.t_liftoff = out.t_touchdown + t;
  double vy = s[3];
  if (!(vy > 0)) return out;
  out.ok = true;
  out.y = s[1] + vy * vy / (2 * g);
  out.vx = s[2];
  out.x = vx0 * out.t_touchdown + l0 * std::sin(alpha) + s[0] + s[2] * vy / g;
  out.liftoff_energy = leg.m * (0.5 * (s[2] * s[2] + vy * vy) + g * s[1]);
  if (variational) {
    // Event-time correction: dS_lo = S - f (grad e . S) / (grad e . f), e = |r| - l0.
    State8 ds;
    rhs(s, ds, 0);
    double l = std::hypot(s[0], s[1]);
    double num = (s[0] * s[4] + s[1] * s[5]) / l, den = (s[0] * ds[0] + s[1] * ds[1]) / l;
    double dry = s[5] - ds[1] * num / den, dvy = s[7] - ds[3] * num / den;
    out.slope = dry + vy * dvy / g;
  }
  return out;
}

inline Leg linear_leg(double m, double k, double l0, double g = 9.81) {
  return {m, g, l0, [=](double l) { return k * (l0 - l); }, [=](double) { return -k; }};
}

// Eq. 13-14 written out: F = k(l) (l0 - l), k(l) = c_rot / s_seg (phi(l0) - phi(l)) /
// ((l - l0) sin(phi(l)/2)), phi(l) = 2 acos(l / (2 s_seg)).
inline Leg rectified_leg(double m, double c_rot, double s_seg, double l0, double g = 9.81) {
  auto phi = [=](double l) { return 2 * std::acos(l / (2 * s_seg)); };
  auto force = [=](double l) {
    if (l == l0) return 0.0;
    double k_l = c_rot / s_seg * (phi(l0) - phi(l)) / ((l - l0) * std::sin(phi(l) / 2));
    return k_l * (l0 - l);
  };
  return {m, g, l0, force, nullptr};
}

}  // namespace hoplab::reference
