#include "hoplab/sim/knee_torque.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "hoplab/core/errors.hpp"

namespace hoplab {
namespace {

using Branch = std::vector<std::pair<double, double>>;  // (deflection, torque), sorted

double interpolate(const Branch& b, double x) {
  auto it =
      std::lower_bound(b.begin(), b.end(), x,
                       [](const std::pair<double, double>& p, double v) { return p.first < v; });
  if (it == b.begin()) return it->second;
  if (it == b.end()) return b.back().second;
  const auto& [x1, y1] = *it;
  const auto& [x0, y0] = *(it - 1);
  return x1 > x0 ? y0 + (y1 - y0) * (x - x0) / (x1 - x0) : y1;
}

// NaN or infinite samples make every number below meaningless (NaN gave r^2 = 1), and a
// deflection that does not vary has no stiffness (rounding gave 21.33 N m/rad).
void check_stance(const std::vector<double>& d, const std::vector<double>& tau, int hop) {
  for (std::size_t i = 0; i < d.size(); ++i)
    if (!std::isfinite(d[i]) || !std::isfinite(tau[i]))
      throw InputError(
          "trace",
          "finite knee_deflection and tau_knee on the stance rows of hop " + std::to_string(hop),
          "knee_deflection " + format_number(d[i]) + ", tau_knee " + format_number(tau[i]) +
              " at stance row " + std::to_string(i + 1));
  const auto [lo, hi] = std::minmax_element(d.begin(), d.end());
  if (!(*hi - *lo > 1e-12 * std::max(std::abs(*lo), std::abs(*hi))))
    throw InputError("trace",
                     "a stance whose knee deflection varies (hop " + std::to_string(hop) +
                         "; a line needs two distinct deflections)",
                     "knee_deflection " + format_number(*lo) + " rad on every stance row");
}

// Least squares tau = c d + b from centred sums (no cancellation of large sums).
void fit_line(const std::vector<double>& d, const std::vector<double>& tau, KneeTorqueCurve& c) {
  const double n = static_cast<double>(d.size());
  double d_mean = 0, tau_mean = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    d_mean += d[i] / n;
    tau_mean += tau[i] / n;
  }
  double sdd = 0, sdt = 0, stt = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    sdd += (d[i] - d_mean) * (d[i] - d_mean);
    sdt += (d[i] - d_mean) * (tau[i] - tau_mean);
    stt += (tau[i] - tau_mean) * (tau[i] - tau_mean);
  }
  c.stiffness = sdt / sdd;
  c.offset = tau_mean - c.stiffness * d_mean;
  double ss_res = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double r = tau[i] - (c.stiffness * d[i] + c.offset);
    ss_res += r * r;
  }
  c.r_squared = stt > 0 ? 1 - ss_res / stt : 1.0;  // a constant torque is fitted exactly
}

}  // namespace

KneeTorqueCurve knee_torque_curve(const Trace& trace, int hop) {
  const auto &hops = trace.column("hop"), &phase = trace.column("phase");
  const auto &deflection = trace.column("knee_deflection"), &torque = trace.column("tau_knee");
  std::vector<double> d, tau;
  for (std::size_t i = 0; i < hops.size(); ++i)
    if (hops[i] == hop && phase[i] == 1) {
      d.push_back(deflection[i]);
      tau.push_back(torque[i]);
    }
  KneeTorqueCurve c;
  c.rows = static_cast<int>(d.size());
  if (c.rows < 3) throw InputError("hop", "a hop with at least 3 stance rows", std::to_string(hop));
  check_stance(d, tau, hop);
  // Loading runs to the extreme deflection on the side where the knee is at mid-stance (the
  // extension past the touchdown angle near lift-off is part of unloading).
  const double side = d[d.size() / 2] < 0 ? -1.0 : 1.0;
  std::size_t turn = 0;
  for (std::size_t i = 1; i < d.size(); ++i)
    if (side * d[i] > side * d[turn]) turn = i;
  for (std::size_t i = 0; i < turn; ++i)
    c.stored_work += 0.5 * (tau[i] + tau[i + 1]) * (d[i + 1] - d[i]);
  c.stored_work = std::abs(c.stored_work);

  Branch load, unload;
  for (std::size_t i = 0; i <= turn; ++i) load.emplace_back(d[i], tau[i]);
  for (std::size_t i = turn; i < d.size(); ++i) unload.emplace_back(d[i], tau[i]);
  std::sort(load.begin(), load.end());
  std::sort(unload.begin(), unload.end());
  const double lo = std::max(load.front().first, unload.front().first);
  const double hi = std::min(load.back().first, unload.back().first);
  constexpr int kGrid = 400;
  double area = 0;
  for (int j = 0; j < kGrid && hi > lo; ++j) {
    const double x = lo + (hi - lo) * (j + 0.5) / kGrid;
    area += (interpolate(load, x) - interpolate(unload, x)) * (hi - lo) / kGrid;
  }
  c.enclosed_area = std::abs(area);
  c.hysteresis = c.stored_work > 0 ? c.enclosed_area / c.stored_work : 0.0;

  fit_line(d, tau, c);
  return c;
}

}  // namespace hoplab
