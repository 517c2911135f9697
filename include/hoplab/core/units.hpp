#pragma once
// The SI unit of each documented column name (README "CSV columns"); "" for unknown or
// dimensionless columns (phase, flags, ratios).
#include <string>

namespace hoplab {

std::string unit_of_column(const std::string& name);

}  // namespace hoplab
