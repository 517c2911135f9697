#include "hoplab/lua/spec.hpp"

#include <cmath>
#include <cstdlib>

#include "hoplab/core/errors.hpp"

namespace hoplab::lua {

namespace {
Param make(std::string name, ParamType type, std::string fallback, std::string doc) {
  Param param;
  param.name = std::move(name);
  param.type = type;
  param.fallback = std::move(fallback);
  param.doc = std::move(doc);
  char* end = nullptr;
  const double value = std::strtod(param.fallback.c_str(), &end);
  if (!param.fallback.empty() && *end == '\0') param.number_default = value;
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
  return param.number_default ? param.fallback : "";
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
