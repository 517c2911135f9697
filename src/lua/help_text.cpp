#include "help_text.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>

namespace hoplab::lua {
namespace {

constexpr int kMinWidth = 40;

std::string type_text(const Param& param) {
  switch (param.type) {
    case ParamType::number:
      return "number";
    case ParamType::integer:
      return "integer";
    case ParamType::boolean:
      return "boolean";
    case ParamType::string:
      return "string";
    case ParamType::choice: {
      std::string text;
      for (const auto& option : param.choices)
        text += (text.empty() ? "\"" : " | \"") + option + "\"";
      return text;
    }
    case ParamType::numbers:
      return param.count ? "list of " + std::to_string(param.count) + " numbers"
                         : "list of numbers";
    case ParamType::strings:
      return "list of strings";
    case ParamType::table:
      return "table";
    case ParamType::value:
      return param.type_text;
  }
  return "value";
}

// "number (N/m), default 4000: leg stiffness; must be > 0"
std::string param_text(const Param& param) {
  std::string text = type_text(param);
  if (!param.unit.empty()) text += " (" + param.unit + ")";
  if (param.required()) {
    text += ", required";
  } else if (param.fallback == "none") {  // no default: leaving it out means "not used"
    text += ", optional";
  } else if (!param.fallback.empty()) {
    const bool quoted = param.type == ParamType::choice || param.type == ParamType::string;
    text += ", default " + (quoted ? "\"" + param.fallback + "\"" : param.fallback);
  }
  text += ": " + param.doc;
  const bool numeric = param.type == ParamType::number || param.type == ParamType::integer ||
                       param.type == ParamType::numbers;
  const std::string rule = param.rule.text();
  if (numeric && rule != "finite" && rule != "a number" && rule != "a whole number")
    text += "; " + (param.type == ParamType::numbers ? "each " : std::string("must be ")) + rule;
  return text;
}

// Name-aligned entries: "    name   text wrapped under itself".
void append_entries(std::ostringstream& out,
                    const std::vector<std::pair<std::string, std::string>>& entries, int width,
                    int indent) {
  std::size_t name_width = 0;
  for (const auto& entry : entries) name_width = std::max(name_width, entry.first.size());
  const int text_indent = indent + static_cast<int>(name_width) + 2;
  for (const auto& [name, text] : entries) {
    std::string head = std::string(indent, ' ') + name;
    head.resize(text_indent, ' ');
    out << head << wrap(text, width, text_indent, text_indent) << "\n";
  }
}

void append_params(std::ostringstream& out, const std::vector<Param>& params, int width,
                   int indent) {
  std::vector<std::pair<std::string, std::string>> entries;
  for (const Param& param : params) entries.emplace_back(param.name, param_text(param));
  append_entries(out, entries, width, indent);
  for (const Param& param : params)
    if (param.fields) {
      out << std::string(indent, ' ') << param.name << " = {...} takes:\n";
      append_params(out, *param.fields, width, indent + 2);
    }
}

void append_fields(std::ostringstream& out, const std::vector<Field>& fields, int width) {
  std::vector<std::pair<std::string, std::string>> entries;
  for (const Field& field : fields)
    entries.emplace_back(field.name,
                         (field.unit.empty() ? "" : "(" + field.unit + ") ") + field.doc);
  append_entries(out, entries, width, 4);
}

}  // namespace

int terminal_width() {
  int width = 0;
  if (const char* columns = std::getenv("COLUMNS")) width = std::atoi(columns);
  struct winsize size {};
  if (width <= 0 && isatty(STDOUT_FILENO) && ioctl(STDOUT_FILENO, TIOCGWINSZ, &size) == 0)
    width = size.ws_col;
  if (width <= 0) width = 80;
  return std::max(width, kMinWidth);
}

std::string wrap(const std::string& text, int width, int indent, int first_indent) {
  std::istringstream words(text);
  std::string word, out, line;
  int line_indent = first_indent;
  while (words >> word) {
    const int length =
        line_indent + static_cast<int>(line.size() + (line.empty() ? 0 : 1) + word.size());
    if (!line.empty() && length > width) {
      out += line + "\n" + std::string(indent, ' ');
      line.clear();
      line_indent = indent;
    }
    line += (line.empty() ? "" : " ") + word;
  }
  return out + line;
}

std::string function_help(const FunctionSpec& spec, const std::string& name, int width) {
  FunctionSpec named = spec;
  named.name = name;
  std::ostringstream out;
  out << wrap(signature(named), width, 4, 0) << "\n";
  out << "  " << wrap(spec.summary, width, 2, 2) << "\n";
  if (!spec.params.empty()) {
    out << (spec.shape == CallShape::positional ? "Arguments:\n" : "Options:\n");
    append_params(out, spec.params, width, 2);
  }
  if (!spec.returns.empty()) out << "Returns " << wrap(spec.returns, width, 2, 8) << "\n";
  if (spec.fields) append_fields(out, *spec.fields, width);
  if (spec.columns) {
    out << "Trace columns:\n";
    append_fields(out, *spec.columns, width);
  }
  if (!spec.example.empty()) {
    out << "Example:\n";
    std::istringstream lines(spec.example);
    for (std::string line; std::getline(lines, line);) out << "  " << line << "\n";
  }
  return out.str();
}

std::string fields_help(const std::string& title, const std::vector<Field>& fields, int width) {
  std::ostringstream out;
  out << wrap(title, width, 2, 0) << "\n";
  append_fields(out, fields, width);
  return out.str();
}

std::string overview_line(const std::string& name, const std::string& summary, int width) {
  std::string head = "  " + name;
  const int indent = 24;
  if (static_cast<int>(head.size()) + 2 > indent)
    return head + "\n" + std::string(indent, ' ') + wrap(summary, width, indent, indent);
  head.resize(indent, ' ');
  return head + wrap(summary, width, indent, indent);
}

}  // namespace hoplab::lua
