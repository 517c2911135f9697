#include "hoplab/lua/spec.hpp"

#include <cmath>
#include <cstdlib>

#include "hoplab/core/errors.hpp"

namespace hoplab::lua {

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

namespace {
Param make(std::string name, ParamType type, std::string fallback, std::string doc) {
  Param param;
  param.name = std::move(name);
  param.type = type;
  param.fallback = std::move(fallback);
  param.doc = std::move(doc);
  return param;
}
}  // namespace

Param number(std::string name, std::string unit, std::string fallback, std::string doc, Rule rule) {
  Param param = make(std::move(name), ParamType::number, std::move(fallback), std::move(doc));
  param.unit = std::move(unit);
  param.rule = std::move(rule);
  return param;
}

Param integer(std::string name, std::string fallback, std::string doc, Rule rule) {
  Param param = make(std::move(name), ParamType::integer, std::move(fallback), std::move(doc));
  param.rule = std::move(rule);
  return param;
}

Param boolean(std::string name, std::string fallback, std::string doc) {
  return make(std::move(name), ParamType::boolean, std::move(fallback), std::move(doc));
}

Param text(std::string name, std::string fallback, std::string doc) {
  return make(std::move(name), ParamType::string, std::move(fallback), std::move(doc));
}

Param choice(std::string name, std::string fallback, std::vector<std::string> choices,
             std::string doc) {
  Param param = make(std::move(name), ParamType::choice, std::move(fallback), std::move(doc));
  param.choices = std::move(choices);
  return param;
}

Param numbers(std::string name, std::string unit, std::string fallback, std::string doc, Rule rule,
              std::size_t count) {
  Param param = number(std::move(name), std::move(unit), std::move(fallback), std::move(doc),
                       std::move(rule));
  param.type = ParamType::numbers;
  param.count = count;
  return param;
}

Param strings(std::string name, std::string fallback, std::string doc) {
  return make(std::move(name), ParamType::strings, std::move(fallback), std::move(doc));
}

Param table(std::string name, const std::vector<Param>* fields, std::string fallback,
            std::string doc) {
  Param param = make(std::move(name), ParamType::table, std::move(fallback), std::move(doc));
  param.fields = fields;
  return param;
}

Param value(std::string name, std::string type_text, std::string fallback, std::string doc) {
  Param param = make(std::move(name), ParamType::value, std::move(fallback), std::move(doc));
  param.type_text = std::move(type_text);
  return param;
}

const Param* FunctionSpec::find(const std::string& key) const {
  for (const Param& param : params)
    if (param.name == key) return &param;
  return nullptr;
}

namespace {
// The default as a call would write it ("4000", "\"linear\"", "true"), or "" when the default
// is not a literal ("the model's", "l0 cos(alpha)").
std::string literal(const Param& param) {
  if (param.required() || param.fallback.empty() || param.fallback == "none") return "";
  if (param.type == ParamType::choice || param.type == ParamType::string)
    return "\"" + param.fallback + "\"";
  if (param.fallback == "true" || param.fallback == "false") return param.fallback;
  char* end = nullptr;
  std::strtod(param.fallback.c_str(), &end);
  return *end == '\0' ? param.fallback : "";
}
}  // namespace

std::string signature(const FunctionSpec& spec) {
  const bool positional = spec.shape == CallShape::positional;
  std::string text = spec.name + (positional ? "(" : "{");
  for (std::size_t i = 0; i < spec.params.size(); ++i) {
    const Param& param = spec.params[i];
    text += (i ? ", " : "") + param.name;
    if (!positional) text += "=" + literal(param);
  }
  text += positional ? ")" : "}";
  return spec.returns.empty() ? text : text + " -> " + spec.returns;
}

}  // namespace hoplab::lua
