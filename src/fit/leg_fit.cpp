// The leg fit (leg_fit.hpp): the targets' residuals as a function of the free coordinates,
// minimised by least_squares.
#include "hoplab/fit/leg_fit.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <set>

#include "hoplab/core/errors.hpp"

namespace hoplab {
namespace {

void check_targets(const std::vector<LegTarget>& targets) {
  if (targets.empty()) throw InputError("targets", "at least one target", "none");
  std::set<std::string> names;
  for (const LegTarget& t : targets) {
    paper_target(t.name);  // an unknown name is an InputError naming the known ones
    if (!names.insert(t.name).second) throw InputError("targets", "names without repeats", t.name);
    if (!std::isfinite(t.paper))
      throw InputError(t.name + ".paper", "finite", format_number(t.paper));
    if (!(t.tolerance > 0 && std::isfinite(t.tolerance)))
      throw InputError(t.name + ".tolerance", "> 0 and finite", format_number(t.tolerance));
  }
}

// The total mass as the user wrote it (4.295 + 1.055 + 0.05 kg reads 5.4, not 5.3999999999999995).
std::string mass_text(double kg) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", kg);
  return text;
}

// The physical limits a coordinate's bounds must respect.
void check_physical(const std::string& name, double lo, double hi, double total) {
  const std::string field = name.substr(name.find('.') + 1);
  const std::string bounds = "{" + format_number(lo) + ", " + format_number(hi) + "}";
  bool ok = std::isfinite(lo) && std::isfinite(hi) && lo < hi;
  std::string rule;
  if (field == "mass") {
    rule = "within (0, " + mass_text(total) + ") kg (the total mass)";
    ok = ok && lo > 0 && hi < total;
  } else if (field == "length") {
    rule = "within (0, 10] m";
    ok = ok && lo > 0 && hi <= 10;
  } else if (field == "com_fraction") {
    rule = "within (0, 1)";
    ok = ok && lo > 0 && hi < 1;
  } else {
    rule = "within [0, 1]";
    ok = ok && lo >= 0 && hi <= 1;
  }
  if (!ok) throw InputError("bounds." + name, "ordered and " + rule, bounds);
}

std::vector<FitParameter> fit_parameters(const LegFitSpec& spec,
                                         std::vector<LegCoordinate>& coordinates) {
  std::vector<FitParameter> out;
  const double total = spec.start.total_mass();
  double heaviest_segments = 0;
  for (const std::string& name : spec.free) {
    const double start = leg_coordinate(spec.start, name);  // InputError for unknown names
    LegCoordinate c;
    for (const LegCoordinate& known : leg_coordinates())
      if (known.name == name) c = known;
    auto given = spec.bounds.find(name);
    if (given != spec.bounds.end()) std::tie(c.lower, c.upper) = given->second;
    check_physical(name, c.lower, c.upper, total);
    if (c.name.find(".mass") != std::string::npos) heaviest_segments += c.upper - start;
    coordinates.push_back(c);
    out.push_back({name, start, c.lower, c.upper});
  }
  for (const auto& [name, bounds] : spec.bounds) {
    bool freed = false;
    for (const std::string& f : spec.free) freed = freed || f == name;
    if (!freed) throw InputError("bounds", "bounds of free coordinates only", name);
  }
  const double lightest_body = spec.start.body_mass - heaviest_segments;
  if (!(lightest_body > 0))
    throw InputError("bounds", "segment masses that leave the main body a positive mass",
                     "a body of " + format_number(lightest_body) + " kg at the upper bounds");
  return out;
}

LegParams leg_at(const LegFitSpec& spec, const std::vector<double>& x) {
  LegParams leg = spec.start;
  for (std::size_t i = 0; i < x.size(); ++i) leg = with_leg_coordinate(leg, spec.free[i], x[i]);
  leg.knee = spec.setup.knee;
  return leg;
}

std::vector<double> residuals_of(const std::vector<LegTarget>& targets,
                                 const std::vector<Readout>& readouts) {
  std::vector<double> r;
  for (std::size_t i = 0; i < targets.size(); ++i)
    r.push_back(target_residual(targets[i], readouts[i].value));
  return r;
}

}  // namespace

LegFitResult fit_leg(const LegFitSpec& spec) {
  const auto begin = std::chrono::steady_clock::now();
  validate(spec.start);
  validate(spec.setup);
  check_targets(spec.targets);
  std::vector<LegCoordinate> coordinates;
  const std::vector<FitParameter> parameters = fit_parameters(spec, coordinates);
  std::vector<std::string> names;
  for (const LegTarget& t : spec.targets) names.push_back(t.name);

  std::vector<Readout> start_readouts;
  auto residuals = [&](const std::vector<double>& x) {
    std::vector<Readout> readouts = leg_readouts(leg_at(spec, x), names, spec.setup);
    if (start_readouts.empty()) start_readouts = readouts;  // the first call is the start
    return residuals_of(spec.targets, readouts);
  };
  LegFitResult result;
  result.fit = least_squares(parameters, residuals, spec.options);
  result.leg = leg_at(spec, result.fit.x);
  // The computations are deterministic: this repeats the best evaluation's values.
  const std::vector<Readout> fitted = leg_readouts(result.leg, names, spec.setup);
  for (std::size_t i = 0; i < spec.targets.size(); ++i) {
    LegFitRow row;
    row.target = spec.targets[i];
    row.start = start_readouts[i];
    row.fitted = fitted[i];
    row.start_residual = target_residual(row.target, row.start.value);
    row.residual = target_residual(row.target, row.fitted.value);
    row.met = target_met(row.residual);
    result.rows.push_back(row);
  }
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    LegFitParameter p;
    p.coordinate = coordinates[i];
    p.start = parameters[i].start;
    p.fitted = result.fit.x[i];
    const double margin = 1e-3 * (p.coordinate.upper - p.coordinate.lower);
    p.at_bound = p.fitted - p.coordinate.lower < margin || p.coordinate.upper - p.fitted < margin;
    result.parameters.push_back(p);
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return result;
}

}  // namespace hoplab
