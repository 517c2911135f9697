#pragma once
// The SI unit of each documented column name (README "CSV columns"); "" for unknown or
// dimensionless columns (phase, flags, ratios). The standard gravity that every model defaults to.
#include <string>

namespace hoplab {

inline constexpr double kStandardGravity = 9.81;  // m/s^2, the default g of every model

std::string unit_of_column(const std::string& name);
// True for columns that hold counts, indices or flags (hop, phase, stable, n_fixed, ...): their
// values are whole numbers, shown as integers.
bool is_count_column(const std::string& name);

}  // namespace hoplab
