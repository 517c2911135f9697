#pragma once
// The text help() prints, made from the specs (spec.hpp) and wrapped at the terminal's width.
#include <string>
#include <vector>

#include "hoplab/lua/binding.hpp"
#include "hoplab/lua/spec.hpp"

namespace hoplab::lua {

// Columns of the terminal on standard output ($COLUMNS, then the tty's size), 80 otherwise;
// never below 40.
int terminal_width();

// `text` broken into lines of at most `width` columns, each after `indent` spaces (the first
// line after `first_indent`); words longer than a line stay whole.
std::string wrap(const std::string& text, int width, int indent, int first_indent);

// A function: its call with every option and default, what it does, each option with its type,
// unit, default and rule, what it returns (fields with units), the trace columns it writes,
// and its example. `name` is the name it was registered under ("slip:step").
std::string function_help(const FunctionSpec& spec, const std::string& name, int width);

// "TITLE" then one aligned line per field: "    name   (unit) doc".
std::string fields_help(const std::string& title, const std::vector<Field>& fields, int width);

// One line of an overview: the name and the summary.
std::string overview_line(const std::string& name, const std::string& summary, int width);

}  // namespace hoplab::lua
