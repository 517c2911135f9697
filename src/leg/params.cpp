#include "hoplab/leg/params.hpp"

#include <cmath>
#include <string>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/quantity_rules.hpp"

namespace hoplab {

namespace {

void validate_segment(const Segment& segment, const std::string& name) {
  check_fields(parameter_table<Segment>(), segment, name + ".");
  const std::string com = name + ".com";
  if (!(segment.com >= 0 && segment.com <= segment.length))
    throw InputError(com, "within [0, " + name + ".length = " + format_number(segment.length) + "]",
                     format_number(segment.com));
  const std::string inertia = name + ".inertia";
  if (segment.com == 0 && segment.inertia == 0)
    throw InputError(inertia,
                     "> 0 when " + com + " is 0 (the segment needs inertia about its joint)",
                     format_number(segment.inertia));
}

}  // namespace

template <>
const ParameterTable<Segment>& parameter_table<Segment>() {
  static const ParameterTable<Segment> table = {
      number_field("mass", &Segment::mass, "kg", rules::mass(), "segment mass"),
      number_field("length", &Segment::length, "m", rules::length(),
                   "joint to joint (or to the foot)"),
      number_field("com", &Segment::com, "m", Rule::finite(),
                   "distance of the CoM from the proximal joint, in [0, length]"),
      number_field("inertia", &Segment::inertia, "kg m^2", Rule::nonnegative(),
                   "rotational inertia about the segment's CoM"),
  };
  return table;
}

template <>
const ParameterTable<LegParams>& parameter_table<LegParams>() {
  static const ParameterTable<LegParams> table = {
      number_field("body_mass", &LegParams::body_mass, "kg", rules::mass(),
                   "main body mass (motors, gearboxes, springs)"),
      choice_field("knee", &LegParams::knee, {"forward", "backward"},
                   "knee direction: forward (Fig. 1c, phi_knee < 0) or backward (Fig. 1b)"),
  };
  return table;
}

const char* knee_name(Knee knee) {
  return knee == Knee::forward ? "forward" : "backward";
}

Knee knee_from_name(const std::string& name) {
  if (name == "forward") return Knee::forward;
  if (name == "backward") return Knee::backward;
  throw InputError("knee", "\"forward\" or \"backward\"", "\"" + name + "\"");
}

void validate(const LegParams& params) {
  check_fields(parameter_table<LegParams>(), params);
  validate_segment(params.thigh, "thigh");
  validate_segment(params.shank, "shank");
}

nlohmann::json to_json(const LegParams& p) {
  auto segment = [](const Segment& s) {
    nlohmann::json j = nlohmann::json::object();
    add_fields_to_json(parameter_table<Segment>(), s, j);
    return j;
  };
  nlohmann::json j = {{"thigh", segment(p.thigh)}, {"shank", segment(p.shank)}};
  add_fields_to_json(parameter_table<LegParams>(), p, j);
  j["total_mass"] = p.total_mass();
  return j;
}

LegParams leg_from_json(const nlohmann::json& j) {
  LegParams p;
  read_fields_from_json(parameter_table<LegParams>(), j, p);
  read_fields_from_json(parameter_table<Segment>(), j.at("thigh"), p.thigh);
  read_fields_from_json(parameter_table<Segment>(), j.at("shank"), p.shank);
  validate(p);
  return p;
}

}  // namespace hoplab
