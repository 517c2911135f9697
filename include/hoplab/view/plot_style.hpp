#pragma once
// How a plot's text and styles reach gnuplot: user strings as gnuplot string expressions that
// are never substituted or executed, the colour palette, colour names and dash styles.
#include <string>

namespace hoplab {

// A user's text (a title, a label, a column name, the output path) as a gnuplot string
// expression that gnuplot never substitutes or executes.
std::string gnuplot_string(const std::string& text);

// "lc rgb '#rrggbb'" for curve `index` of a plot or for an asked colour (line_color; validated:
// InputError otherwise), and "dt N" for its dash.
std::string line_color_option(const std::string& color, std::size_t index,
                              const std::string& parameter);
std::string dash_option(const std::string& dash, std::size_t index, const std::string& parameter);

}  // namespace hoplab
