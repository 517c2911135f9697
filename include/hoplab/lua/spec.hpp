#pragma once
// The API contract of every Lua function: its options (type, unit, default, rule and meaning),
// what it returns, the trace columns it writes, and an example. One FunctionSpec per function
// drives both the option reading (Options, args.hpp), which refuses to read an option the spec
// does not declare, and help(), so the two cannot drift.
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hoplab/core/rule.hpp"

namespace hoplab::lua {

enum class ParamType {
  number,   // a finite number (its Rule)
  integer,  // a whole number (its Rule, Rule::whole)
  boolean,
  string,
  choice,   // one of `choices`
  numbers,  // a list of numbers (each obeys the Rule; `count` of them when count > 0)
  strings,  // a list of strings
  table,    // a nested options table described by `fields`
  value,    // anything else the binding reads itself (a model, a terrain, a function, ...)
};

// One option of a function (or one positional argument).
struct Param {
  std::string name;
  ParamType type = ParamType::number;
  std::string unit;      // SI unit of a number ("N/m"); "" when dimensionless or not a number
  std::string fallback;  // the default as help() shows it ("4000", "l0 cos(alpha)"); see below
  std::string doc;       // what it is, one line
  Rule rule = Rule::finite();
  std::vector<std::string> choices;  // ParamType::choice
  std::string type_text;             // ParamType::value: "hop.Leg", "Terrain | number | h(x)"
  const std::vector<Param>* fields = nullptr;  // ParamType::table
  std::size_t count = 0;                       // ParamType::numbers: exact length when > 0

  bool required() const { return fallback == kRequired; }
  // The default as a number when `fallback` is one ("4000"), parsed once by the builders below
  // (so reading an absent option parses nothing).
  std::optional<double> number_default;
  static inline const std::string kRequired = "required";
};

// Builders, so a spec reads as a table: number("k", "N/m", "4000", "leg stiffness", positive).
Param number(std::string name, std::string unit, std::string fallback, std::string doc,
             Rule rule = Rule::finite());
Param integer(std::string name, std::string fallback, std::string doc, Rule rule);
Param boolean(std::string name, std::string fallback, std::string doc);
Param text(std::string name, std::string fallback, std::string doc);
Param choice(std::string name, std::string fallback, std::vector<std::string> choices,
             std::string doc);
Param numbers(std::string name, std::string unit, std::string fallback, std::string doc,
              Rule rule = Rule::finite(), std::size_t count = 0);
Param strings(std::string name, std::string fallback, std::string doc);
Param table(std::string name, const std::vector<Param>* fields, std::string fallback,
            std::string doc);
Param value(std::string name, std::string type_text, std::string fallback, std::string doc);

// A field of what a function returns, or a trace column.
struct Field {
  std::string name;
  std::string unit;
  std::string doc;
};

enum class CallShape {
  options,     // f{key = value, ...}: `params` are the keys of one options table
  positional,  // f(a, b, ...): `params` are the arguments in order
};

struct FunctionSpec {
  FunctionSpec(std::string name_, std::string summary_, std::vector<Param> params_ = {},
               CallShape shape_ = CallShape::options, std::string returns_ = "",
               const std::vector<Field>* fields_ = nullptr,
               const std::vector<Field>* columns_ = nullptr, std::string example_ = "")
      : name(std::move(name_)),
        summary(std::move(summary_)),
        params(std::move(params_)),
        shape(shape_),
        returns(std::move(returns_)),
        fields(fields_),
        columns(columns_),
        example(std::move(example_)) {}

  std::string name;     // "hop.slip", "m:step" (m: the object the method is called on)
  std::string summary;  // one line
  std::vector<Param> params;
  CallShape shape = CallShape::options;
  std::string returns;                          // what comes back, one line ("a hop.Slip model")
  const std::vector<Field>* fields = nullptr;   // the fields of the returned table
  const std::vector<Field>* columns = nullptr;  // the columns of the trace it makes
  std::string example;                          // a short Lua example

  // The parameter called `name`, or nullptr.
  const Param* find(const std::string& name) const;
};

// A class of objects (hop.Slip, hop.Trace): its name and what it is.
struct ClassSpec {
  std::string name;
  std::string summary;
};

// "hop.slip{m=5.4, k=4000, ...} -> a hop.Slip model": the call with every option and default.
std::string signature(const FunctionSpec& spec);

}  // namespace hoplab::lua
