#include "hoplab/core/errors.hpp"

#include <charconv>
#include <cmath>

namespace hoplab {

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  // Shortest round-trip form, fixed or scientific, whichever is shorter ("4000", "1e-300").
  auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
  return std::string(buffer, end);
}

namespace {
std::string shown(const std::string& value) {
  return value.size() <= kMaxShownValue ? value : value.substr(0, kMaxShownValue - 3) + "...";
}
}  // namespace

InputError::InputError(const std::string& parameter, const std::string& rule,
                       const std::string& got)
    : std::invalid_argument(parameter + " must be " + rule + ", got " + shown(got)) {}

InputError::InputError(const std::string& message) : std::invalid_argument(message) {}

double require_finite(const std::string& parameter, double value) {
  if (!std::isfinite(value)) throw InputError(parameter, "finite", format_number(value));
  return value;
}

double require_positive(const std::string& parameter, double value) {
  if (!(value > 0) || !std::isfinite(value))
    throw InputError(parameter, "> 0 and finite", format_number(value));
  return value;
}

double require_nonnegative(const std::string& parameter, double value) {
  if (!(value >= 0) || !std::isfinite(value))
    throw InputError(parameter, ">= 0 and finite", format_number(value));
  return value;
}

}  // namespace hoplab
