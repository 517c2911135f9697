#pragma once
// The rule a number obeys, in one place: the text that errors and help() show, and the check.
// Every layer validates through a Rule, and one rule per physical quantity lives in
// quantity_rules.hpp, so a parameter is checked by the same rule in C++, Lua and help().
#include <limits>
#include <string>

namespace hoplab {

class Rule {
 public:
  static Rule finite();             // any finite number
  static Rule any_number();         // NaN and infinities allowed too
  static Rule positive();           // > 0
  static Rule nonnegative();        // >= 0
  static Rule above(double lo);     // > lo
  static Rule at_least(double lo);  // >= lo
  static Rule open(double lo, double hi, std::string lo_text = "", std::string hi_text = "");
  static Rule closed(double lo, double hi);       // [lo, hi]
  static Rule open_closed(double lo, double hi);  // (lo, hi]
  static Rule whole(double lo, double hi);        // a whole number in [lo, hi]
  static Rule limit();                            // > 0, or +infinity (math.huge) for no limit

  // "> 0", "in (-pi/2, pi/2)", "a whole number in [1, 1000000]"
  std::string text() const;
  // Throws InputError(parameter, text(), value) when `value` breaks the rule.
  void check(const std::string& parameter, double value) const;
  bool whole_number() const { return whole_; }
  bool allows_nonfinite() const { return nonfinite_; }

 private:
  double lo_ = -std::numeric_limits<double>::infinity();
  double hi_ = std::numeric_limits<double>::infinity();
  bool lo_open_ = true, hi_open_ = true, whole_ = false, nonfinite_ = false, unlimited_ = false;
  std::string lo_text_, hi_text_;  // "-pi/2" instead of -1.5707963267948966
};

}  // namespace hoplab
