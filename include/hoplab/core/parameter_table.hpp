#pragma once
// Declare once: one table per parameter struct lists each field's name (as Lua, JSON and error
// messages spell it), unit, rule, meaning and how to reach it in the struct; its default is
// whatever the struct's initialiser says. From the table come the struct's validation
// (check_fields), its JSON (add_fields_to_json), the Lua options that read it and help()
// (lua/parameter_options.hpp), and the generated API reference, so no option, rule or default
// is written twice. In the manner of Drake's Serialize() and MuJoCo's X-macros, with member
// pointers instead of macros.
#include <cstddef>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/rule.hpp"

namespace hoplab {

enum class FieldKind {
  number,           // double
  optional_number,  // std::optional<double>: unset means what `unset_text` says
  integer,          // int, a whole number
  choice,           // an enum (or bool) named by `choices`, in the enum's order
};

template <class S>
struct ParameterField {
  std::string name;
  FieldKind kind = FieldKind::number;
  std::string unit;  // SI unit ("N/m"); "" when dimensionless
  Rule rule = Rule::finite();
  std::string doc;                   // one line
  std::vector<std::string> choices;  // choice: the names of the enum's values, in order
  std::string unset_text;            // optional_number: what an unset value means
  bool required = false;             // the struct's value is no default: a call must give it
  // The field's value as a number (a choice: the index of its name), whether it is set
  // (always, but for an optional number), and how to set or unset it.
  std::function<double(const S&)> get;
  std::function<bool(const S&)> is_set;
  std::function<void(S&, double)> set;
  std::function<void(S&)> unset;

  // The index of the choice called `name`, or nullopt when no choice has that name.
  std::optional<std::size_t> choice_index(const std::string& name) const {
    for (std::size_t i = 0; i < choices.size(); ++i)
      if (choices[i] == name) return i;
    return std::nullopt;
  }
};

template <class S>
using ParameterTable = std::vector<ParameterField<S>>;

// The table of a parameter struct, specialised next to the struct it describes.
template <class S>
const ParameterTable<S>& parameter_table();

// Builders, so a table reads as one: number_field("k", &SpringLaw::k, "N/m", rules::stiffness(),
// "leg stiffness").
template <class S>
ParameterField<S> number_field(std::string name, double S::*member, std::string unit, Rule rule,
                               std::string doc) {
  ParameterField<S> f;
  f.name = std::move(name);
  f.unit = std::move(unit);
  f.rule = std::move(rule);
  f.doc = std::move(doc);
  f.get = [member](const S& s) { return s.*member; };
  f.is_set = [](const S&) { return true; };
  f.set = [member](S& s, double value) { s.*member = value; };
  return f;
}

template <class S>
ParameterField<S> optional_field(std::string name, std::optional<double> S::*member,
                                 std::string unit, Rule rule, std::string unset_text,
                                 std::string doc) {
  ParameterField<S> f;
  f.name = std::move(name);
  f.kind = FieldKind::optional_number;
  f.unit = std::move(unit);
  f.rule = std::move(rule);
  f.doc = std::move(doc);
  f.unset_text = std::move(unset_text);
  f.get = [member](const S& s) { return (s.*member).value_or(0.0); };
  f.is_set = [member](const S& s) { return (s.*member).has_value(); };
  f.set = [member](S& s, double value) { s.*member = value; };
  f.unset = [member](S& s) { (s.*member).reset(); };
  return f;
}

template <class S>
ParameterField<S> integer_field(std::string name, int S::*member, Rule rule, std::string doc) {
  ParameterField<S> f;
  f.name = std::move(name);
  f.kind = FieldKind::integer;
  f.rule = std::move(rule);
  f.doc = std::move(doc);
  f.get = [member](const S& s) { return static_cast<double>(s.*member); };
  f.is_set = [](const S&) { return true; };
  f.set = [member](S& s, double value) { s.*member = static_cast<int>(value); };
  return f;
}

// An enum (or bool) field whose values 0, 1, ... are named `choices`.
template <class S, class E>
ParameterField<S> choice_field(std::string name, E S::*member, std::vector<std::string> choices,
                               std::string doc) {
  ParameterField<S> f;
  f.name = std::move(name);
  f.kind = FieldKind::choice;
  f.rule = Rule::whole(0, static_cast<double>(choices.size()) - 1);
  f.choices = std::move(choices);
  f.doc = std::move(doc);
  f.get = [member](const S& s) { return static_cast<double>(static_cast<int>(s.*member)); };
  f.is_set = [](const S&) { return true; };
  f.set = [member](S& s, double value) { s.*member = static_cast<E>(static_cast<int>(value)); };
  return f;
}

// The field `field` of the member struct `member`, as a field of S (the stall torque of the
// hip's actuator as a field of the actuator limits).
template <class S, class Sub>
ParameterField<S> nested_field(Sub S::*member, const ParameterField<Sub>& field) {
  ParameterField<S> f;
  f.name = field.name;
  f.kind = field.kind;
  f.unit = field.unit;
  f.rule = field.rule;
  f.doc = field.doc;
  f.choices = field.choices;
  f.unset_text = field.unset_text;
  f.required = field.required;
  f.get = [member, get = field.get](const S& s) { return get(s.*member); };
  f.is_set = [member, is_set = field.is_set](const S& s) { return is_set(s.*member); };
  f.set = [member, set = field.set](S& s, double value) { set(s.*member, value); };
  if (field.unset) f.unset = [member, unset = field.unset](S& s) { unset(s.*member); };
  return f;
}

// `field` under another name.
template <class S>
ParameterField<S> renamed(ParameterField<S> field, std::string name) {
  field.name = std::move(name);
  return field;
}

// Every field of the member struct `member` as fields of S (SlipParams holds a SpringLaw).
template <class S, class Sub>
void append_fields(ParameterTable<S>& table, Sub S::*member, const ParameterTable<Sub>& sub) {
  for (const ParameterField<Sub>& field : sub) table.push_back(nested_field(member, field));
}

// `field` with no default: a call must give it.
template <class S>
ParameterField<S> required(ParameterField<S> field) {
  field.required = true;
  return field;
}

// The field called `name`, or nullptr.
template <class S>
const ParameterField<S>* find_field(const ParameterTable<S>& table, const std::string& name) {
  for (const ParameterField<S>& field : table)
    if (field.name == name) return &field;
  return nullptr;
}

// Checks every set field against its rule; throws InputError naming `prefix` + the field.
template <class S>
void check_fields(const ParameterTable<S>& table, const S& params, const std::string& prefix = "") {
  for (const ParameterField<S>& field : table)
    if (field.is_set(params)) field.rule.check(prefix + field.name, field.get(params));
}

// The field's value as JSON: a number, a choice's name; an unset optional is null.
template <class S>
nlohmann::json field_json(const ParameterField<S>& field, const S& params) {
  if (!field.is_set(params)) return nullptr;
  const double value = field.get(params);
  if (field.kind == FieldKind::choice) return field.choices.at(static_cast<std::size_t>(value));
  if (field.kind == FieldKind::integer) return static_cast<int>(value);
  return value;
}

// Adds every field that is set to `j` (the sidecar's record of the struct).
template <class S>
void add_fields_to_json(const ParameterTable<S>& table, const S& params, nlohmann::json& j) {
  for (const ParameterField<S>& field : table)
    if (field.is_set(params)) j[field.name] = field_json(field, params);
}

// Sets every field of `params` from the members of the JSON object `j` that add_fields_to_json
// wrote (a choice by its name); a missing or mistyped member is an nlohmann::json exception.
template <class S>
void read_fields_from_json(const ParameterTable<S>& table, const nlohmann::json& j, S& params) {
  for (const ParameterField<S>& field : table) {
    if (field.kind == FieldKind::optional_number && !j.contains(field.name)) continue;
    const nlohmann::json& value = j.at(field.name);
    if (field.kind != FieldKind::choice) {
      field.set(params, value.get<double>());
      continue;
    }
    const std::string name = value.get<std::string>();
    const std::optional<std::size_t> index = field.choice_index(name);
    if (!index)
      throw InputError(field.name, "one of the names of " + field.name, "\"" + name + "\"");
    field.set(params, static_cast<double>(*index));
  }
}

}  // namespace hoplab
