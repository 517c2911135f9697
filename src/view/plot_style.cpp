#include "hoplab/view/plot_style.hpp"

#include <algorithm>
#include <cctype>
#include <map>

#include "hoplab/core/errors.hpp"
#include "hoplab/view/plot.hpp"

namespace hoplab {
namespace {

const std::map<std::string, std::string>& named_colors() {
  static const std::map<std::string, std::string> colors = {
      {"black", "#000000"},   {"blue", "#1f77b4"},   {"red", "#d62728"},   {"green", "#2ca02c"},
      {"orange", "#ff7f0e"},  {"purple", "#9467bd"}, {"brown", "#8c564b"}, {"pink", "#e377c2"},
      {"grey", "#7f7f7f"},    {"gray", "#7f7f7f"},   {"olive", "#bcbd22"}, {"cyan", "#17becf"},
      {"magenta", "#c000c0"}, {"navy", "#1b2a6b"}};
  return colors;
}

const char* const kDashes[] = {"solid", "dashed", "dotted", "dashdot"};

bool hex_color(const std::string& text) {
  return text.size() == 7 && text[0] == '#' &&
         std::all_of(text.begin() + 1, text.end(),
                     [](char c) { return std::isxdigit(static_cast<unsigned char>(c)); });
}

}  // namespace

// Single-quoted gnuplot strings get no backquote substitution (`cmd`), no macro expansion
// (@name) and no backslash escapes. A line break cannot appear raw (it would end the command and
// start another), and gnuplot 5.4 misreads a doubled quote at the start of a string ('''b'), so
// the text is cut at line breaks and quotes and the pieces are joined with constant
// double-quoted strings: 'it'."'".'s'."\n".'line 2'. NUL bytes, which would cut gnuplot's line
// short, are dropped.
std::string gnuplot_string(const std::string& text) {
  std::string out = "'";
  for (const char c : text) {
    if (c == '\n') {
      out += "'.\"\\n\".'";
    } else if (c == '\r') {
      out += "'.\"\\r\".'";
    } else if (c == '\'') {
      out += "'.\"'\".'";
    } else if (c != '\0') {
      out += c;
    }
  }
  return out + "'";
}

// Twelve colours told apart in print and by most colour-blind readers (Tableau 10 with black and
// navy): a group of up to 12 curves never repeats a colour.
const std::vector<std::string>& plot_palette() {
  static const std::vector<std::string> palette = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                                   "#9467bd", "#8c564b", "#e377c2", "#17becf",
                                                   "#000000", "#bcbd22", "#7f7f7f", "#1b2a6b"};
  return palette;
}

const std::vector<std::string>& plot_color_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& [name, hex] : named_colors()) out.push_back(name);
    return out;
  }();
  return names;
}

std::string line_color_option(const std::string& color, std::size_t index,
                              const std::string& parameter) {
  const std::vector<std::string>& palette = plot_palette();
  if (color.empty()) return "lc rgb '" + palette[index % palette.size()] + "'";
  if (hex_color(color)) return "lc rgb '" + color + "'";
  auto named = named_colors().find(color);
  if (named != named_colors().end()) return "lc rgb '" + named->second + "'";
  std::string names;
  for (const auto& name : plot_color_names()) names += (names.empty() ? "" : ", ") + name;
  throw InputError(parameter, "\"#rrggbb\" or a colour name (" + names + ")", "\"" + color + "\"");
}

std::string dash_option(const std::string& dash, std::size_t index, const std::string& parameter) {
  if (dash.empty()) return "dt " + std::to_string(index / plot_palette().size() % 4 + 1);
  for (std::size_t i = 0; i < 4; ++i)
    if (dash == kDashes[i]) return "dt " + std::to_string(i + 1);
  throw InputError(parameter, "one of \"solid\", \"dashed\", \"dotted\", \"dashdot\"",
                   "\"" + dash + "\"");
}

}  // namespace hoplab
