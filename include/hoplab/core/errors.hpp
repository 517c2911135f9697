#pragma once
// Errors that cross layers. Bad input is an InputError whose message names the parameter, the
// rule and the value ("k must be > 0, got -5"); C++ below lua/ never knows which Lua function
// the user called: the binding boundary (lua/binding.hpp) prefixes that name, so the user reads
// "hop.slip: k must be > 0, got -5". Physical failures (a fall) are results, not errors.
#include <cstddef>
#include <stdexcept>
#include <string>

namespace hoplab {

// A number as messages show it: whole numbers in full ("-5", "4000"), others to at most
// kMessageDigits significant digits ("0.1", "0.499833", "1e-7"), "nan", "inf". Data (CSV,
// sidecars) keep full precision; this is for people reading a message.
constexpr int kMessageDigits = 6;
std::string format_number(double value);
// An angle range as messages show it: radians, and degrees beside them
// ("[0.00872665, 0.785398] rad ([0.5, 45] deg)").
std::string format_angle_range(double lo, double hi);

class InputError : public std::invalid_argument {
 public:
  // "parameter must be rule, got value"; a `got` longer than kMaxShownValue characters is cut
  // ("...") so a huge string never floods the message.
  InputError(const std::string& parameter, const std::string& rule, const std::string& got);
  // Free-form message; it must still name the parameter, the rule and the value.
  explicit InputError(const std::string& message);
};

// Thrown by poll_interrupt() when the user pressed Ctrl-C.
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(const std::string& message = "interrupted") : std::runtime_error(message) {}
};

inline constexpr std::size_t kMaxShownValue = 60;  // characters of a value echoed in a message

// Checks used by model constructors; each throws InputError naming the parameter.
double require_finite(const std::string& parameter, double value);
double require_positive(const std::string& parameter, double value);
double require_nonnegative(const std::string& parameter, double value);

}  // namespace hoplab
