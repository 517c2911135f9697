#include "hoplab/core/errors.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace hoplab {

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  // A whole number in full ("4000", "9007199254740992"); any other rounded to 6 significant
  // digits, then in its shortest form, fixed or scientific ("0.499833", "400" for
  // 399.9999999999999, "1e-4", "1e-300").
  if (!(value == std::floor(value) && std::fabs(value) < 1e16)) {
    auto rounded_end = std::to_chars(buffer, buffer + sizeof buffer, value,
                                     std::chars_format::general, kMessageDigits)
                           .ptr;
    std::from_chars(buffer, rounded_end, value);
  }
  auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
  std::string text(buffer, end);
  // "3e+09" -> "3e9", "1e-07" -> "1e-7": exponents as people write them.
  if (auto e = text.find('e'); e != std::string::npos) {
    std::string exponent = text.substr(e + 1);
    const bool negative = exponent[0] == '-';
    exponent.erase(0, exponent[0] == '-' || exponent[0] == '+' ? 1 : 0);
    exponent.erase(0, std::min(exponent.find_first_not_of('0'), exponent.size() - 1));
    text = text.substr(0, e + 1) + (negative ? "-" : "") + exponent;
  }
  return text;
}

std::string format_angle_range(double lo, double hi) {
  const double deg = 180 / M_PI;
  return "[" + format_number(lo) + ", " + format_number(hi) + "] rad ([" + format_number(lo * deg) +
         ", " + format_number(hi * deg) + "] deg)";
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
