#include "hoplab/core/trace.hpp"

#include <unordered_set>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/units.hpp"

namespace hoplab {

Trace::Trace(std::vector<std::string> names, std::vector<std::string> units)
    : names_(std::move(names)), units_(std::move(units)), columns_(names_.size()) {
  if (names_.empty()) throw InputError("columns", "a non-empty list", "an empty one");
  std::unordered_set<std::string> seen;
  for (const auto& name : names_) {
    if (name.empty()) throw InputError("columns", "non-empty names", "\"\"");
    if (!seen.insert(name).second)
      throw InputError("columns", "unique names", "\"" + name + "\" twice");
  }
  if (units_.empty())
    for (const auto& name : names_) units_.push_back(unit_of_column(name));
  if (units_.size() != names_.size())
    throw InputError("units", "one per column (" + std::to_string(names_.size()) + ")",
                     std::to_string(units_.size()));
}

Trace Trace::from_columns(std::vector<std::string> names, std::vector<std::vector<double>> data,
                          std::vector<std::string> units) {
  Trace trace(std::move(names), std::move(units));
  if (data.size() != trace.names_.size())
    throw InputError("data", "one column per name", std::to_string(data.size()));
  for (std::size_t i = 1; i < data.size(); ++i)
    if (data[i].size() != data[0].size())
      throw InputError("data", "columns of equal length",
                       trace.names_[0] + " has " + std::to_string(data[0].size()) + " rows, " +
                           trace.names_[i] + " has " + std::to_string(data[i].size()));
  trace.columns_ = std::move(data);
  return trace;
}

std::optional<std::size_t> Trace::find(const std::string& name) const {
  for (std::size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name) return i;
  return std::nullopt;
}

const std::vector<double>& Trace::column(const std::string& name) const {
  auto index = find(name);
  if (!index) throw InputError("name", "a column of this trace", "\"" + name + "\"");
  return columns_[*index];
}

void Trace::push(const double* values, std::size_t count) {
  if (count != names_.size())
    throw InputError("row", std::to_string(names_.size()) + " values", std::to_string(count));
  for (std::size_t i = 0; i < count; ++i) columns_[i].push_back(values[i]);
}

}  // namespace hoplab
