#pragma once
// Errors that cross layers. Bad input is an InputError whose message names the parameter, the
// rule and the value ("k must be > 0, got -5"); C++ below lua/ never knows which Lua function
// the user called: the binding boundary (lua/binding.hpp) prefixes that name, so the user reads
// "hop.slip: k must be > 0, got -5". Physical failures (a fall) are results, not errors.
#include <cstddef>
#include <stdexcept>
#include <string>

namespace hoplab {

// Shortest decimal text that reads back as the same double ("-5", "0.1", "nan", "inf").
std::string format_number(double value);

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
