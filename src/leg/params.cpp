#include "hoplab/leg/params.hpp"

#include <cmath>
#include <string>

#include "hoplab/core/errors.hpp"

namespace hoplab {

namespace {

void validate_segment(const Segment& segment, const std::string& name) {
  require_positive((name + ".mass").c_str(), segment.mass);
  require_positive((name + ".length").c_str(), segment.length);
  const std::string com = name + ".com";
  require_finite(com.c_str(), segment.com);
  if (!(segment.com >= 0 && segment.com <= segment.length))
    throw InputError(com, "within [0, " + name + ".length = " + format_number(segment.length) + "]",
                     format_number(segment.com));
  const std::string inertia = name + ".inertia";
  require_nonnegative(inertia.c_str(), segment.inertia);
  if (segment.com == 0 && segment.inertia == 0)
    throw InputError(inertia,
                     "> 0 when " + com + " is 0 (the segment needs inertia about its joint)",
                     format_number(segment.inertia));
}

}  // namespace

const char* knee_name(Knee knee) {
  return knee == Knee::forward ? "forward" : "backward";
}

Knee knee_from_name(const std::string& name) {
  if (name == "forward") return Knee::forward;
  if (name == "backward") return Knee::backward;
  throw InputError("knee", "\"forward\" or \"backward\"", "\"" + name + "\"");
}

void validate(const LegParams& params) {
  require_positive("body_mass", params.body_mass);
  validate_segment(params.thigh, "thigh");
  validate_segment(params.shank, "shank");
  if (params.knee != Knee::forward && params.knee != Knee::backward)
    throw InputError("knee", "\"forward\" or \"backward\"",
                     std::to_string(static_cast<int>(params.knee)));
}

nlohmann::json to_json(const LegParams& p) {
  auto segment = [](const Segment& s) {
    return nlohmann::json{
        {"mass", s.mass}, {"length", s.length}, {"com", s.com}, {"inertia", s.inertia}};
  };
  return {{"body_mass", p.body_mass},
          {"thigh", segment(p.thigh)},
          {"shank", segment(p.shank)},
          {"knee", knee_name(p.knee)},
          {"total_mass", p.total_mass()}};
}

}  // namespace hoplab
