#include "hoplab/slipic/slipic_params.hpp"

#include <utility>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/quantity_rules.hpp"
#include "hoplab/leg/inverse_kinematics.hpp"

namespace hoplab {

template <>
const ParameterTable<SlipicParams>& parameter_table<SlipicParams>() {
  static const ParameterTable<SlipicParams> table = [] {
    ParameterTable<SlipicParams> t = {
        number_field("l0", &SlipicParams::l0, "m", rules::length(),
                     "touchdown length l0- (CoG to foot)"),
        number_field("g", &SlipicParams::g, "m/s^2", rules::gravity(), "gravity"),
        number_field("reach_margin", &SlipicParams::reach_margin, "m", Rule::nonnegative(),
                     "a dE > 0 is refused when l0+ comes closer than this to the stretched leg"),
    };
    append_fields(t, &SlipicParams::spring, parameter_table<SpringLaw>());
    append_fields(t, &SlipicParams::stance, parameter_table<StanceSettings>());
    append_fields(t, &SlipicParams::edge, parameter_table<EdgeContactRule>());
    return t;
  }();
  return table;
}

void validate(const SlipicParams& p) {
  validate(p.leg);
  // Issue 27: body_mass = 1e308 overflowed the energies and the impact loss read "nan J";
  // beyond 1e6 kg no spring of this leg carries it anyway.
  for (auto [name, mass] :
       {std::pair{"body_mass", p.leg.body_mass}, std::pair{"thigh.mass", p.leg.thigh.mass},
        std::pair{"shank.mass", p.leg.shank.mass}})
    if (!(mass <= 1e6)) throw InputError(name, "<= 1e6 kg (SLIPic)", format_number(mass));
  validate(equivalent_slip(p));
  const LegLengthRange reach = leg_length_range(p.leg);
  if (!(p.l0 > reach.l_min && p.l0 < reach.l_max))
    throw InputError("l0",
                     "within (" + format_number(reach.l_min) + ", " + format_number(reach.l_max) +
                         ") (the leg's CoG-to-foot reach, knee bent)",
                     format_number(p.l0));
  check_fields(parameter_table<SlipicParams>(), p);
  if (!(p.reach_margin < reach.l_max - p.l0))
    throw InputError("reach_margin",
                     "< " + format_number(reach.l_max - p.l0) + " m (the leg's reach " +
                         format_number(reach.l_max) + " m less l0)",
                     format_number(p.reach_margin));
}

SlipParams equivalent_slip(const SlipicParams& p) {
  return {p.leg.total_mass(), p.l0, p.g, p.spring, p.stance, p.edge};
}

nlohmann::json to_json(const SlipicParams& p) {
  nlohmann::json j = to_json(equivalent_slip(p));
  j["model"] = "slipic";
  j["leg"] = to_json(p.leg);
  j["reach_margin"] = p.reach_margin;
  return j;
}

}  // namespace hoplab
