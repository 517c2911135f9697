#pragma once
// Parameters of the SLIP model (paper sec. II.A): point mass on a massless spring leg. Plain
// struct; validate() checks every field and throws InputError(parameter, ...).
#include <nlohmann/json.hpp>
#include <optional>

#include "hoplab/core/parameter_table.hpp"
#include "hoplab/core/units.hpp"
#include "hoplab/slip/spring_law.hpp"

namespace hoplab {

enum class StanceIntegratorKind { odeint, cvode };

// The stance integrator and its tolerances (SLIP and SLIPic).
struct StanceSettings {
  StanceIntegratorKind integrator = StanceIntegratorKind::odeint;
  // Unset: the integrator's default (default_rtol/atol).
  std::optional<double> rtol, atol;
};

// What a touchdown at a step edge is (SLIP and SLIPic): a foot that lands on a riser's face, or
// within foot_radius of a step edge, would slide off it on a real leg, so the step fails with
// edge_contact, unless allow_edge_contact restores the point foot that stands anywhere.
struct EdgeContactRule {
  double foot_radius = 1e-3;  // m, as the simulated leg's foot
  bool allow_edge_contact = false;
};

struct SlipParams {
  double m = 5.4;    // kg
  double l0 = 0.30;  // m, rest (= touchdown) length
  double g = kStandardGravity;
  // The leg spring: linear k, or rectified (eq. 13-14) with s_seg and c_rot (unset: the
  // stiffness at rest equals k).
  SpringLaw spring;
  StanceSettings stance;
  EdgeContactRule edge;
};

double default_rtol(StanceIntegratorKind integrator);
double default_atol(StanceIntegratorKind integrator);

// integrator, rtol, atol
template <>
const ParameterTable<StanceSettings>& parameter_table<StanceSettings>();
// foot_radius, edge_contact
template <>
const ParameterTable<EdgeContactRule>& parameter_table<EdgeContactRule>();
// m, l0, g, then those of the spring law, the stance settings and the edge rule.
template <>
const ParameterTable<SlipParams>& parameter_table<SlipParams>();

// Each throws InputError naming the first bad parameter (the table's rules, then the rules
// that join fields).
void validate(const SlipParams& params);
// rtol, atol: positive, below 0.01.
void validate(const StanceSettings& settings);
// foot_radius in (0, 0.05] m.
void validate(const EdgeContactRule& rule);
nlohmann::json to_json(const SlipParams& params);
// integrator, rtol and atol (with the defaults filled in) added to `j`.
void add_to_json(const StanceSettings& settings, nlohmann::json& j);
// foot_radius and edge_contact ("fail" or "allow") added to `j`.
void add_to_json(const EdgeContactRule& rule, nlohmann::json& j);

}  // namespace hoplab
