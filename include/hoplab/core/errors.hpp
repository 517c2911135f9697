#pragma once
// Errors that cross layers. Bad input is an InputError whose message names the function, the
// parameter, the rule and the value ("hop.slip: k must be > 0, got -5"); the Lua layer turns
// every C++ exception into a Lua error. Physical failures (a fall) are results, not errors.
#include <stdexcept>
#include <string>

namespace hoplab {

// Shortest decimal text that reads back as the same double ("-5", "0.1", "nan", "inf").
std::string format_number(double value);

class InputError : public std::invalid_argument {
 public:
  // "function: parameter must be rule, got value"
  InputError(const std::string& function, const std::string& parameter, const std::string& rule,
             const std::string& got);
  // Free-form message; it must still name function, parameter and value.
  explicit InputError(const std::string& message);
};

// Thrown by poll_interrupt() when the user pressed Ctrl-C.
class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted") {}
};

// Checks used by model constructors; each throws InputError naming function and parameter.
double require_finite(const char* function, const char* parameter, double value);
double require_positive(const char* function, const char* parameter, double value);
double require_nonnegative(const char* function, const char* parameter, double value);

}  // namespace hoplab
