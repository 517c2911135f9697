#include "hoplab/core/rule.hpp"

#include <cmath>

#include "hoplab/core/errors.hpp"

namespace hoplab {

Rule Rule::finite() {
  return Rule();
}

Rule Rule::any_number() {
  Rule rule;
  rule.nonfinite_ = true;
  return rule;
}

Rule Rule::positive() {
  return above(0);
}

Rule Rule::nonnegative() {
  return at_least(0);
}

Rule Rule::above(double lo) {
  Rule rule;
  rule.lo_ = lo;
  return rule;
}

Rule Rule::at_least(double lo) {
  Rule rule = above(lo);
  rule.lo_open_ = false;
  return rule;
}

Rule Rule::open(double lo, double hi, std::string lo_text, std::string hi_text) {
  Rule rule;
  rule.lo_ = lo;
  rule.hi_ = hi;
  rule.lo_text_ = std::move(lo_text);
  rule.hi_text_ = std::move(hi_text);
  return rule;
}

Rule Rule::closed(double lo, double hi) {
  Rule rule = open(lo, hi);
  rule.lo_open_ = rule.hi_open_ = false;
  return rule;
}

Rule Rule::open_closed(double lo, double hi) {
  Rule rule = open(lo, hi);
  rule.hi_open_ = false;
  return rule;
}

Rule Rule::whole(double lo, double hi) {
  Rule rule = closed(lo, hi);
  rule.whole_ = true;
  return rule;
}

Rule Rule::limit() {
  Rule rule = positive();
  rule.unlimited_ = true;
  return rule;
}

std::string Rule::text() const {
  const std::string lo = lo_text_.empty() ? format_number(lo_) : lo_text_;
  const std::string hi = hi_text_.empty() ? format_number(hi_) : hi_text_;
  std::string range;
  if (std::isinf(hi_) && std::isinf(lo_))
    range = nonfinite_ ? "a number" : "finite";
  else if (std::isinf(hi_))
    range = (lo_open_ ? "> " : ">= ") + lo;
  else if (std::isinf(lo_))
    range = (hi_open_ ? "< " : "<= ") + hi;
  else
    range = std::string("in ") + (lo_open_ ? "(" : "[") + lo + ", " + hi + (hi_open_ ? ")" : "]");
  if (unlimited_) return range + " (math.huge: no limit)";
  if (!whole_) return range;
  return "a whole number" + (range == "finite" ? std::string() : " " + range);
}

void Rule::check(const std::string& parameter, double value) const {
  if (unlimited_ && value == std::numeric_limits<double>::infinity()) return;
  if (std::isnan(value) || std::isinf(value)) {
    if (nonfinite_) return;
    const std::string rule = text();
    throw InputError(parameter, rule == "finite" || whole_ ? rule : "finite and " + rule,
                     format_number(value));
  }
  const bool below = lo_open_ ? !(value > lo_) : !(value >= lo_);
  const bool over = hi_open_ ? !(value < hi_) : !(value <= hi_);
  if (below || over || (whole_ && value != std::floor(value)))
    throw InputError(parameter, text(), format_number(value));
}

}  // namespace hoplab
