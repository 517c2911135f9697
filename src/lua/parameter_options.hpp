#pragma once
// The Lua face of a parameter table (core/parameter_table.hpp): the options a function declares
// for a struct (name, unit, default from the struct, rule, meaning) and the reader that fills
// the struct from an options table, so a binding writes neither an option list nor a reader.
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "hoplab/core/parameter_table.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/spec.hpp"
#include "hoplab/lua/values.hpp"

namespace hoplab::lua {

// The option of `field` whose default is `defaults`' value (`fallback`, when given, writes the
// default's text instead: "the preset's (fig2: 1.2, paper: 0.4)").
template <class S>
Param option_param(const ParameterField<S>& field, const S& defaults,
                   const std::function<std::string(const ParameterField<S>&)>& fallback = {}) {
  const double value = field.get(defaults);
  std::string shown = field.required ? Param::kRequired
                      : fallback     ? fallback(field)
                                     : display_number(value);
  switch (field.kind) {
    case FieldKind::number:
      return number(field.name, field.unit, shown, field.doc, field.rule);
    case FieldKind::optional_number:
      return number(field.name, field.unit,
                    field.is_set(defaults) ? display_number(value) : field.unset_text, field.doc,
                    field.rule);
    case FieldKind::integer:
      return integer(field.name, shown, field.doc, field.rule);
    case FieldKind::choice:
      return choice(field.name,
                    fallback ? shown : field.choices.at(static_cast<std::size_t>(value)),
                    field.choices, field.doc);
  }
  throw std::logic_error("hoplab: field " + field.name + " has no option kind");
}

// Every field of `table` as an option.
template <class S>
std::vector<Param> option_params(
    const ParameterTable<S>& table, const S& defaults = S{},
    const std::function<std::string(const ParameterField<S>&)>& fallback = {}) {
  std::vector<Param> params;
  params.reserve(table.size());
  for (const ParameterField<S>& field : table)
    params.push_back(option_param(field, defaults, fallback));
  return params;
}

// Sets each field of `params` that `options` gives (checked by its rule); the others keep the
// struct's value, its default.
template <class S>
void read_fields(Options& options, const ParameterTable<S>& table, S& params) {
  for (const ParameterField<S>& field : table) {
    const char* key = field.name.c_str();
    if (field.kind == FieldKind::choice) {
      if (!options.has(key)) continue;
      // Options::choice has checked the name against the spec's choices, the table's.
      field.set(params, static_cast<double>(*field.choice_index(options.choice(key))));
    } else if (field.kind == FieldKind::integer) {
      if (field.required)
        field.set(params, options.integer(key));
      else if (auto value = options.optional_integer(key))
        field.set(params, *value);
    } else if (field.required) {
      field.set(params, options.number(key));
    } else if (auto value = options.optional_number(key)) {
      field.set(params, *value);
    }
  }
}

// {name = value, ...} of every field that is set (a choice by its name).
template <class S>
void push_fields(lua_State* L, const ParameterTable<S>& table, const S& params) {
  lua_createtable(L, 0, static_cast<int>(table.size()));
  for (const ParameterField<S>& field : table) {
    if (!field.is_set(params)) continue;
    const double value = field.get(params);
    if (field.kind == FieldKind::choice)
      set_string(L, field.name.c_str(), field.choices.at(static_cast<std::size_t>(value)));
    else if (field.kind == FieldKind::integer)
      set_integer(L, field.name.c_str(), static_cast<long long>(value));
    else
      set_number(L, field.name.c_str(), value);
  }
}

}  // namespace hoplab::lua
