#include "analysis_detail.hpp"
#include "hoplab/analysis/sweep.hpp"
#include "hoplab/core/errors.hpp"

namespace hoplab {
namespace {

std::vector<double> evenly_spaced(double lo, double hi, int n) {
  std::vector<double> values;
  for (int i = 0; i < n; ++i) values.push_back(lo + (hi - lo) * i / (n - 1));
  return values;
}

}  // namespace

SweepSpec stability_map_sweep(const StepModel& model, const StabilityMapSpec& spec) {
  analysis_detail::check_scan(spec.E, "alpha_min", spec.alpha_min, "alpha_max", spec.alpha_max,
                              spec.n_alpha);
  analysis_detail::check_scan(spec.E, "k_min", spec.k_min, "k_max", spec.k_max, spec.n_k);
  require_positive("k_min", spec.k_min);
  for (double alpha : {spec.alpha_min, spec.alpha_max}) {
    StepCommand probe;
    probe.alpha = alpha;
    analysis_detail::check_command(probe);
  }
  SweepSpec sweep;
  sweep.variants = {{&model, 0.0}};
  sweep.alpha = evenly_spaced(spec.alpha_min, spec.alpha_max, spec.n_alpha);
  sweep.k = evenly_spaced(spec.k_min, spec.k_max, spec.n_k);
  sweep.E = {spec.E};
  sweep.y_min = spec.y_min;
  sweep.y_max = spec.y_max;
  sweep.n_heights = spec.n_heights;
  sweep.basins = false;
  return sweep;
}

}  // namespace hoplab
