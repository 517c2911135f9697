#pragma once
// A Trace is a table of named, equal-length double columns (a columnar time series) with the
// unit of each column and free-form metadata (model parameters) for the CSV sidecar.
#include <cstddef>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace hoplab {

class Trace {
 public:
  // Units default to the documented unit of each standard column name (core/units.hpp).
  explicit Trace(std::vector<std::string> names, std::vector<std::string> units = {});
  // A trace from whole columns; throws InputError when their lengths differ.
  static Trace from_columns(std::vector<std::string> names, std::vector<std::vector<double>> data,
                            std::vector<std::string> units = {});

  std::size_t column_count() const { return names_.size(); }
  std::size_t row_count() const { return columns_.empty() ? 0 : columns_.front().size(); }
  const std::vector<std::string>& names() const { return names_; }
  const std::vector<std::string>& units() const { return units_; }
  std::optional<std::size_t> find(const std::string& name) const;
  const std::vector<double>& column(std::size_t index) const { return columns_.at(index); }
  const std::vector<double>& column(const std::string& name) const;  // throws InputError

  // Appends one row; values in column order. Throws InputError on a wrong count.
  void push(const double* values, std::size_t count);
  void push(std::initializer_list<double> values) { push(values.begin(), values.size()); }
  void push(const std::vector<double>& values) { push(values.data(), values.size()); }

  nlohmann::json& metadata() { return metadata_; }
  const nlohmann::json& metadata() const { return metadata_; }

 private:
  std::vector<std::string> names_;
  std::vector<std::string> units_;
  std::vector<std::vector<double>> columns_;
  nlohmann::json metadata_ = nlohmann::json::object();
};

}  // namespace hoplab
