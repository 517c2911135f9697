#include "analysis_detail.hpp"
#include "hoplab/analysis/sweep.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/core/quantity_rules.hpp"

namespace hoplab {
namespace {

std::vector<double> evenly_spaced(double lo, double hi, int n) {
  std::vector<double> values;
  for (int i = 0; i < n; ++i) values.push_back(lo + (hi - lo) * i / (n - 1));
  return values;
}

}  // namespace

template <>
const ParameterTable<StabilityMapSpec>& parameter_table<StabilityMapSpec>() {
  using S = StabilityMapSpec;
  const Rule count = Rule::whole(2, 1e6);
  static const ParameterTable<S> table = {
      required(number_field("alpha_min", &S::alpha_min, "rad", rules::angle_of_attack(),
                            "smallest alpha")),
      required(number_field("alpha_max", &S::alpha_max, "rad", rules::angle_of_attack(),
                            "largest alpha")),
      integer_field("n_alpha", &S::n_alpha, count, "alphas (evenly spaced)"),
      required(number_field("k_min", &S::k_min, "N/m", rules::stiffness(), "smallest k")),
      required(number_field("k_max", &S::k_max, "N/m", rules::stiffness(), "largest k")),
      integer_field("n_k", &S::n_k, count, "stiffnesses (evenly spaced)"),
      required(
          number_field("E", &S::E, "J", Rule::finite(), "energy level m g y + m vx^2 / 2 at apex")),
      required(number_field("y_min", &S::y_min, "m", Rule::finite(), "lowest apex height scanned")),
      required(
          number_field("y_max", &S::y_max, "m", Rule::finite(), "highest apex height scanned")),
      integer_field("n", &S::n_heights, count, "apex heights scanned per cell"),
  };
  return table;
}

SweepSpec stability_map_sweep(const StepModel& model, const StabilityMapSpec& spec) {
  check_fields(parameter_table<StabilityMapSpec>(), spec);
  analysis_detail::check_scan(spec.E, "alpha_min", spec.alpha_min, "alpha_max", spec.alpha_max,
                              spec.n_alpha);
  analysis_detail::check_scan(spec.E, "k_min", spec.k_min, "k_max", spec.k_max, spec.n_k);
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
