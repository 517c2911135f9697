#include "hoplab/analysis/viability_trace.hpp"

#include <cmath>

namespace hoplab {
namespace {

// Columns filled one row at a time, then made into a Trace.
class Columns {
 public:
  void add(std::string name, std::string unit) {
    names_.push_back(std::move(name));
    units_.push_back(std::move(unit));
    data_.emplace_back();
  }
  // Appends one value to the column of that name (columns are filled in the order added).
  void put(double value) { data_[next_++ % data_.size()].push_back(value); }
  Trace trace() && {
    return Trace::from_columns(std::move(names_), std::move(data_), std::move(units_));
  }

 private:
  std::vector<std::string> names_, units_;
  std::vector<std::vector<double>> data_;
  std::size_t next_ = 0;
};

double flag(bool value) {
  return value ? 1.0 : 0.0;
}

void add_state_columns(Columns& c, const StateGrid& grid) {
  c.add("state", "");
  if (grid.kind == StateKind::normalized_height) c.add("s", "");
  c.add("y", "m");
  c.add("vx", "m/s");
  c.add("E", "J");
}

void put_state(Columns& c, const StateActionMap& map, std::size_t state) {
  const Apex apex = map.states().apex(state, 0.0, map.mass(), map.gravity());
  c.put(double(state + 1));
  if (map.states().kind == StateKind::normalized_height) c.put(map.states().coordinates(state)[0]);
  c.put(apex.y);
  c.put(apex.vx);
  c.put(map.mass() * map.gravity() * apex.y + 0.5 * map.mass() * apex.vx * apex.vx);
}

// The 1-based index of the next_cell landing of a transition, or NaN.
double next_state(const StateActionMap& map, const Transition& t) {
  if (!t.ok()) return NAN;
  const Landing l = landing_of(map.states(), map.next_coordinates(t), GridRule::next_cell);
  return l.count ? double(l.cells[0] + 1) : NAN;
}

void put_range(Columns& c, const DisturbanceRange& r, bool margin_first) {
  if (margin_first) c.put(r.margin);
  c.put(r.lower);
  c.put(r.upper);
  if (!margin_first) c.put(r.margin);
}

void add_metadata(Trace& trace, const StateActionMap& map, const ViabilityResult& result) {
  nlohmann::json codes = nlohmann::json::object();
  for (const auto& [code, name] : outcome_names(map, result)) codes[std::to_string(code)] = name;
  trace.metadata()["rule"] = grid_rule_name(result.rule);
  trace.metadata()["failure_codes"] = codes;
  trace.metadata()["kernel_size"] = result.kernel.size;
  trace.metadata()["viable_pairs"] = result.viable_pairs;
  trace.metadata()["terrain_disturbance"] = map.disturbances();
}

}  // namespace

int outcome_code(const StateActionMap& map, const ViabilityResult& result, std::size_t state,
                 std::size_t action) {
  const Transition& t = map.at(state, action, map.nominal());
  if (t.cell_error) return kCellError;
  if (t.refused) return kRefused;
  if (t.failure != Failure::none) return static_cast<int>(t.failure);
  return result.landings.at(state, action, map.nominal()).count ? 0 : kOffGrid;
}

std::map<int, std::string> outcome_names(const StateActionMap& map, const ViabilityResult& result) {
  std::map<int, std::string> names;
  for (std::size_t s = 0; s < map.state_count(); ++s)
    for (std::size_t a = 0; a < map.action_count(); ++a) {
      const int code = outcome_code(map, result, s, a);
      if (code == kCellError)
        names[code] = "error";
      else if (code == kRefused)
        names[code] = "refused";
      else if (code == kOffGrid)
        names[code] = "off_grid";
      else
        names[code] = failure_name(static_cast<Failure>(code));
    }
  return names;
}

Trace viability_pair_trace(const StateActionMap& map, const ViabilityResult& result) {
  const ActionGrid& actions = map.actions();
  const bool normalized = map.states().kind == StateKind::normalized_height;
  const bool disturbed = map.disturbance_count() > 1;
  Columns c;
  add_state_columns(c, map.states());
  c.add("alpha", "rad");
  if (actions.kind != ActionKind::alpha)
    c.add(actions.second_name(), actions.kind == ActionKind::alpha_k ? "N/m" : "J");
  c.add("y_next", "m");
  c.add("vx_next", "m/s");
  if (normalized) c.add("s_next", "");
  for (const char* name : {"failure", "next_state", "viable", "next_measure"}) c.add(name, "");
  if (disturbed)
    for (const char* name : {"robust_lower", "robust_upper", "robust_margin"}) c.add(name, "m");
  for (std::size_t s = 0; s < map.state_count(); ++s)
    for (std::size_t a = 0; a < map.action_count(); ++a) {
      const std::size_t p = map.pair(s, a);
      const Transition& t = map.at(s, a, map.nominal());
      const StepCommand command = actions.command(a);
      put_state(c, map, s);
      c.put(command.alpha);
      if (actions.kind == ActionKind::alpha_k) c.put(*command.k);
      if (actions.kind == ActionKind::alpha_dE) c.put(command.dE);
      c.put(t.next.y);
      c.put(t.next.vx);
      if (normalized) c.put(t.ok() ? map.next_coordinates(t)[0] : NAN);
      c.put(outcome_code(map, result, s, a));
      c.put(next_state(map, t));
      c.put(flag(result.viable[p]));
      c.put(result.measure.next_measure[p]);
      if (disturbed) put_range(c, result.robustness.pairs[p], false);
    }
  Trace trace = std::move(c).trace();
  add_metadata(trace, map, result);
  return trace;
}

Trace viability_state_trace(const StateActionMap& map, const ViabilityResult& result) {
  const bool disturbed = map.disturbance_count() > 1;
  const bool captured = !result.capture.empty();
  Columns c;
  add_state_columns(c, map.states());
  for (const char* name : {"in_kernel", "viable_actions", "measure", "weighted_measure"})
    c.add(name, "");
  if (disturbed)
    for (const char* name : {"robust_margin", "robust_lower", "robust_upper"}) c.add(name, "m");
  if (captured) {
    c.add("target", "");
    c.add("capture_steps", "");
  }
  for (std::size_t s = 0; s < map.state_count(); ++s) {
    put_state(c, map, s);
    c.put(flag(result.kernel.inside[s]));
    std::size_t viable = 0;
    for (std::size_t a = 0; a < map.action_count(); ++a) viable += result.viable[map.pair(s, a)];
    c.put(double(viable));
    c.put(result.measure.measure[s]);
    c.put(result.measure.weighted_measure[s]);
    if (disturbed) put_range(c, result.robustness.states[s], true);
    if (captured) {
      c.put(flag(result.target[s]));
      c.put(result.capture[s] < 0 ? NAN : double(result.capture[s]));
    }
  }
  Trace trace = std::move(c).trace();
  add_metadata(trace, map, result);
  return trace;
}

}  // namespace hoplab
