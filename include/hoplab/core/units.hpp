#pragma once
// The SI unit of each documented column name (README "CSV columns"); "" for unknown or
// dimensionless columns (phase, flags, ratios). The standard gravity that every model defaults to,
// and the largest coordinate.
#include <string>

namespace hoplab {

inline constexpr double kStandardGravity = 9.81;  // m/s^2, the default g of every model
// The largest |x| (m) of an apex (and the longest random terrain): the models compute in
// absolute coordinates, and up to 1e6 m the rounding of x (1.2e-10 m) stays far below every
// tolerance of their results.
inline constexpr double kMaxPosition = 1e6;

std::string unit_of_column(const std::string& name);
// True for columns that hold counts, indices or flags (hop, phase, stable, n_fixed, ...): their
// values are whole numbers, shown as integers.
bool is_count_column(const std::string& name);

}  // namespace hoplab
