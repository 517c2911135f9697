#include "hoplab/analysis/viability_trace.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <functional>
#include <system_error>
#include <thread>

namespace hoplab {
namespace {

// Columns of a known number of rows, each row filled by whichever thread owns it, then made
// into a Trace (no column grows or moves while it is filled).
class Columns {
 public:
  explicit Columns(std::size_t rows) : rows_(rows) {}
  void add(std::string name, std::string unit) {
    names_.push_back(std::move(name));
    units_.push_back(std::move(unit));
    data_.emplace_back(rows_);
  }
  // Fills one row, its columns in the order they were added.
  class Row {
   public:
    Row(Columns& columns, std::size_t row) : columns_(columns), row_(row) {}
    void put(double value) { columns_.data_[next_++][row_] = value; }

   private:
    Columns& columns_;
    std::size_t row_, next_ = 0;
  };
  Row row(std::size_t index) { return Row(*this, index); }
  Trace trace() && {
    return Trace::from_columns(std::move(names_), std::move(data_), std::move(units_));
  }

 private:
  std::size_t rows_;
  std::vector<std::string> names_, units_;
  std::vector<std::vector<double>> data_;
};

// Runs fill(begin, end) on [0, count) cut into `workers` contiguous pieces, one thread each (the
// calling thread takes the first); the first exception a piece throws is rethrown.
void in_pieces(std::size_t count, int workers,
               const std::function<void(std::size_t, std::size_t)>& fill) {
  const std::size_t pieces =
      std::min<std::size_t>(std::max(workers, 1), std::max<std::size_t>(count, 1));
  std::vector<std::exception_ptr> errors(pieces);
  auto piece = [&](std::size_t i) {
    try {
      fill(count * i / pieces, count * (i + 1) / pieces);
    } catch (...) {
      errors[i] = std::current_exception();
    }
  };
  std::vector<std::thread> threads;
  for (std::size_t i = 1; i < pieces; ++i) {
    try {
      threads.emplace_back(piece, i);
    } catch (const std::system_error&) {  // no more threads to be had: this one does the rest
      piece(i);
    }
  }
  piece(0);
  for (std::thread& thread : threads) thread.join();
  for (const std::exception_ptr& error : errors)
    if (error) std::rethrow_exception(error);
}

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

// The state columns of `state`: state, [s,] y, vx, E.
std::vector<double> state_values(const StateActionMap& map, std::size_t state) {
  const Apex apex = map.states().apex(state, 0.0, map.mass(), map.gravity());
  std::vector<double> values{double(state + 1)};
  if (map.states().kind == StateKind::normalized_height)
    values.push_back(map.states().coordinates(state)[0]);
  values.insert(values.end(),
                {apex.y, apex.vx,
                 map.mass() * map.gravity() * apex.y + 0.5 * map.mass() * apex.vx * apex.vx});
  return values;
}

void put_all(Columns::Row& row, const std::vector<double>& values) {
  for (double v : values) row.put(v);
}

// The 1-based index of the next_cell landing of a transition, or NaN.
double next_state(const StateActionMap& map, const Transition& t) {
  if (!t.ok()) return NAN;
  const Landing l = landing_of(map.states(), map.next_coordinates(t), GridRule::next_cell);
  return l.count ? double(l.cells[0] + 1) : NAN;
}

void put_range(Columns::Row& c, const DisturbanceRange& r, bool margin_first) {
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

namespace {

// The pair rows of the states [begin, end).
void put_pairs(Columns& c, const StateActionMap& map, const ViabilityResult& result,
               std::size_t begin, std::size_t end) {
  const ActionGrid& actions = map.actions();
  const bool normalized = map.states().kind == StateKind::normalized_height;
  const bool disturbed = map.disturbance_count() > 1;
  for (std::size_t s = begin; s < end; ++s) {
    const std::vector<double> state = state_values(map, s);
    for (std::size_t a = 0; a < map.action_count(); ++a) {
      const std::size_t p = map.pair(s, a);
      const Transition& t = map.at(s, a, map.nominal());
      const StepCommand command = actions.command(a);
      Columns::Row row = c.row(p);
      put_all(row, state);
      row.put(command.alpha);
      if (actions.kind == ActionKind::alpha_k) row.put(*command.k);
      if (actions.kind == ActionKind::alpha_dE) row.put(command.dE);
      row.put(t.next.y);
      row.put(t.next.vx);
      if (normalized) row.put(t.ok() ? map.next_coordinates(t)[0] : NAN);
      row.put(outcome_code(map, result, s, a));
      row.put(next_state(map, t));
      row.put(flag(result.viable[p]));
      row.put(result.measure.next_measure[p]);
      if (disturbed) put_range(row, result.robustness.pairs[p], false);
    }
  }
}

}  // namespace

Trace viability_pair_trace(const StateActionMap& map, const ViabilityResult& result, int workers) {
  const ActionGrid& actions = map.actions();
  Columns c(map.state_count() * map.action_count());
  add_state_columns(c, map.states());
  c.add("alpha", "rad");
  if (actions.kind != ActionKind::alpha)
    c.add(actions.second_name(), actions.kind == ActionKind::alpha_k ? "N/m" : "J");
  c.add("y_next", "m");
  c.add("vx_next", "m/s");
  if (map.states().kind == StateKind::normalized_height) c.add("s_next", "");
  for (const char* name : {"failure", "next_state", "viable", "next_measure"}) c.add(name, "");
  if (map.disturbance_count() > 1)
    for (const char* name : {"robust_lower", "robust_upper", "robust_margin"}) c.add(name, "m");
  in_pieces(map.state_count(), workers,
            [&](std::size_t begin, std::size_t end) { put_pairs(c, map, result, begin, end); });
  Trace trace = std::move(c).trace();
  add_metadata(trace, map, result);
  return trace;
}

Trace viability_state_trace(const StateActionMap& map, const ViabilityResult& result) {
  const bool disturbed = map.disturbance_count() > 1;
  const bool captured = !result.capture.empty();
  Columns c(map.state_count());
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
    Columns::Row row = c.row(s);
    put_all(row, state_values(map, s));
    row.put(flag(result.kernel.inside[s]));
    std::size_t viable = 0;
    for (std::size_t a = 0; a < map.action_count(); ++a) viable += result.viable[map.pair(s, a)];
    row.put(double(viable));
    row.put(result.measure.measure[s]);
    row.put(result.measure.weighted_measure[s]);
    if (disturbed) put_range(row, result.robustness.states[s], true);
    if (captured) {
      row.put(flag(result.target[s]));
      row.put(result.capture[s] < 0 ? NAN : double(result.capture[s]));
    }
  }
  Trace trace = std::move(c).trace();
  add_metadata(trace, map, result);
  return trace;
}

}  // namespace hoplab
