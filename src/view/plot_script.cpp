// The gnuplot script of a PlotSpec: data as inline datablocks, one per curve.
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "hoplab/core/errors.hpp"
#include "hoplab/view/plot.hpp"

namespace hoplab {
namespace {

// A user's text (a title, a label, a column name, the output path) as a gnuplot string
// expression that gnuplot never substitutes or executes. Single-quoted strings get no backquote
// substitution (`cmd`), no macro expansion (@name) and no backslash escapes. A line break cannot
// appear raw (it would end the command and start another), and gnuplot 5.4 misreads a doubled
// quote at the start of a string ('''b'), so the text is cut at line breaks and quotes and the
// pieces are joined with constant double-quoted strings: 'it'."'".'s'."\n".'line 2'.
// NUL bytes, which would cut gnuplot's line short, are dropped.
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

std::string number_text(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

// A legend value: four significant digits ("9", "0.25", "4000").
std::string legend_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

std::string join(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

// A column of a series' trace, in display units (rad -> deg when asked).
struct Column {
  const std::vector<double>* values = nullptr;
  std::string name, unit;
  double scale = 1.0;
  double at(std::size_t row) const { return (*values)[row] * scale; }
  std::string label() const { return unit.empty() ? name : name + " (" + unit + ")"; }
};

Column find_column(const Trace& trace, const std::string& name, const char* parameter,
                   bool degrees) {
  auto index = trace.find(name);
  if (!index)
    throw InputError(parameter, "a column of the trace (" + join(trace.names()) + ")",
                     "\"" + name + "\"");
  Column column{&trace.column(*index), name, trace.units()[*index], 1.0};
  if (degrees && column.unit == "rad") {
    column.scale = 180.0 / M_PI;
    column.unit = "deg";
  }
  return column;
}

struct Curve {
  std::string data;  // datablock body
  std::string style;
  std::string title;  // empty: notitle
  bool has_points = false;
};

class ScriptBuilder {
 public:
  explicit ScriptBuilder(const PlotSpec& spec) : spec_(spec) {}

  std::string build(const std::string& output) {
    if (spec_.series.empty()) throw InputError("y", "at least one series to plot", "none");
    for (std::size_t i = 0; i < spec_.series.size(); ++i) add_series(spec_.series[i], i);
    std::vector<const Curve*> drawn;
    for (const Curve& curve : curves_)
      if (curve.has_points) drawn.push_back(&curve);
    if (drawn.empty())
      throw InputError("y", "columns with finite values to plot", "no finite point (after where=)");

    std::ostringstream s;
    const bool svg = output.size() >= 4 && output.compare(output.size() - 4, 4, ".svg") == 0;
    s << "set terminal " << (svg ? "svg" : "pngcairo") << " size " << spec_.width << ","
      << spec_.height << (svg ? " dynamic" : "") << " noenhanced font 'Sans,12'"
      << (svg ? " background rgb 'white'" : "") << "\n";
    s << "set output " << gnuplot_string(output) << "\n";
    s << "set encoding utf8\nset grid\nset border lw 1.2\nset tics out nomirror\n";
    s << key_command() << "\n";
    if (!spec_.title.empty()) s << "set title " << gnuplot_string(spec_.title) << "\n";
    s << "set xlabel " << gnuplot_string(spec_.xlabel.empty() ? x_label_ : spec_.xlabel) << "\n";
    s << "set ylabel " << gnuplot_string(spec_.ylabel.empty() ? y_label() : spec_.ylabel) << "\n";
    if (colored_) {
      s << "set cblabel " << gnuplot_string(color_label_) << "\n";
      s << "set palette defined (0 '#440154', 1 '#3b528b', 2 '#21918c', 3 '#5ec962', "
           "4 '#fde725')\n";
    }
    if (spec_.xrange)
      s << "set xrange [" << number_text((*spec_.xrange)[0]) << ":"
        << number_text((*spec_.xrange)[1]) << "]\n";
    if (spec_.yrange)
      s << "set yrange [" << number_text((*spec_.yrange)[0]) << ":"
        << number_text((*spec_.yrange)[1]) << "]\n";
    for (std::size_t i = 0; i < drawn.size(); ++i)
      s << "$d" << i << " << EOD\n" << drawn[i]->data << "EOD\n";
    s << "plot ";
    for (std::size_t i = 0; i < drawn.size(); ++i) {
      s << (i ? ", \\\n     " : "") << "$d" << i << " " << drawn[i]->style << " "
        << (drawn[i]->title.empty() ? "notitle" : "title " + gnuplot_string(drawn[i]->title));
    }
    s << "\n";
    return s.str();
  }

 private:
  void add_series(const PlotSeries& series, std::size_t index) {
    if (!series.trace) throw InputError("trace", "a trace", "none");
    const Trace& trace = *series.trace;
    const bool degrees = spec_.degrees;
    Column x = find_column(trace, series.x, "x", degrees);
    if (x_label_.empty()) x_label_ = x.label();
    if (series.y.empty()) throw InputError("y", "one or more column names", "none");
    if (series.kind == PlotKind::band && series.y.size() != 2)
      throw InputError("y", "two columns {lower, upper} for a band",
                       std::to_string(series.y.size()) + " columns");
    std::vector<Column> ys;
    for (const auto& name : series.y) ys.push_back(find_column(trace, name, "y", degrees));
    for (const Column& y : ys) {
      if (std::find(y_names_.begin(), y_names_.end(), y.name) == y_names_.end())
        y_names_.push_back(y.name);
      y_units_.insert(y.unit);
    }
    std::optional<Column> where, group, color;
    if (!series.where.empty()) where = find_column(trace, series.where, "where", false);
    if (!series.group.empty()) group = find_column(trace, series.group, "group", degrees);
    if (!series.color.empty()) {
      color = find_column(trace, series.color, "color", degrees);
      colored_ = true;
      color_label_ = color->label();
    }

    auto kept = [&](std::size_t row) {
      return !where || (std::isfinite(where->at(row)) && where->at(row) != 0);
    };
    std::vector<double> groups;
    if (group) {
      std::set<double> values;
      for (std::size_t row = 0; row < trace.row_count(); ++row)
        if (kept(row) && std::isfinite(group->at(row))) values.insert(group->at(row));
      groups.assign(values.begin(), values.end());
    } else {
      groups.push_back(NAN);
    }

    const bool band = series.kind == PlotKind::band;
    for (double g : groups) {
      auto in_group = [&](std::size_t row) { return !group || group->at(row) == g; };
      std::string group_text = group ? group->name + " = " + legend_number(g) +
                                           (group->unit.empty() ? "" : " ") + group->unit
                                     : "";
      // One curve per y column (a band is one curve of both).
      for (std::size_t c = 0; c < (band ? 1 : ys.size()); ++c) {
        Curve curve;
        std::ostringstream data;
        // A row left out breaks the curve unless it shares x with a point on either side (an
        // unstable fixed point next to a stable one of the same sweep cell).
        std::optional<double> last_x;
        std::vector<double> gap_x;
        for (std::size_t row = 0; row < trace.row_count(); ++row) {
          if (!in_group(row)) continue;
          std::vector<double> values = {x.at(row)};
          if (band) {
            values.push_back(ys[0].at(row));
            values.push_back(ys[1].at(row));
          } else {
            values.push_back(ys[c].at(row));
          }
          if (color) values.push_back(color->at(row));
          bool finite = kept(row) && std::all_of(values.begin(), values.end(),
                                                 [](double v) { return std::isfinite(v); });
          if (!finite) {
            gap_x.push_back(values[0]);
            continue;
          }
          if (last_x && std::any_of(gap_x.begin(), gap_x.end(),
                                    [&](double g) { return g != *last_x && g != values[0]; }))
            data << "\n";
          gap_x.clear();
          for (std::size_t v = 0; v < values.size(); ++v)
            data << (v ? " " : "") << number_text(values[v]);
          data << "\n";
          last_x = values[0];
          curve.has_points = true;
        }
        curve.data = data.str();
        const std::string key = group ? series.group + "=" + legend_number(g)
                                      : std::to_string(index) + ":" + ys[c].name;
        const int lc = color_index(key);
        const std::string using_ = band ? "using 1:2:3" : color ? "using 1:2:3" : "using 1:2";
        const std::string paint = color ? "lc palette" : "lc " + std::to_string(lc);
        switch (series.kind) {
          case PlotKind::lines:
            curve.style = using_ + " with lines lw 2 " + paint;
            break;
          case PlotKind::points:
            curve.style = using_ + " with points pt 7 ps 0.9 " + paint;
            break;
          case PlotKind::linespoints:
            curve.style = using_ + " with linespoints lw 2 pt 7 ps 0.7 " + paint;
            break;
          case PlotKind::band:
            curve.style = "using 1:2:3 with filledcurves fs transparent solid 0.25 noborder lc " +
                          std::to_string(lc);
            break;
        }
        if (series.legend) curve.title = curve_title(series, ys, c, group_text);
        curves_.push_back(std::move(curve));
      }
    }
  }

  // "label", "label column" for one of several columns, then ", group = value unit"; a single
  // unlabelled column in groups is named by its group alone.
  static std::string curve_title(const PlotSeries& series, const std::vector<Column>& ys,
                                 std::size_t c, const std::string& group_text) {
    const bool band = series.kind == PlotKind::band;
    std::string title = series.label;
    if (title.empty())
      title = band ? ys[0].name + " .. " + ys[1].name : ys[c].name;
    else if (!band && ys.size() > 1)
      title += " " + ys[c].name;
    if (group_text.empty()) return title;
    if (series.label.empty() && !band && ys.size() == 1) return group_text;
    return title + ", " + group_text;
  }

  std::string key_command() const {
    const std::string& key = spec_.key;
    if (key == "off") return "unset key";
    if (key == "outside") return "set key outside right top";
    if (key == "below" || (colored_ && key == "top right")) return "set key below";
    for (const char* corner : {"top right", "top left", "bottom right", "bottom left"})
      if (key == corner) return "set key inside " + key + " box opaque";
    throw InputError("key",
                     "one of top right, top left, bottom right, bottom left, outside, below, off",
                     "\"" + key + "\"");
  }

  int color_index(const std::string& key) {
    auto it = colors_.find(key);
    if (it != colors_.end()) return it->second;
    int index = static_cast<int>(colors_.size()) % 8 + 1;
    colors_[key] = index;
    return index;
  }

  std::string y_label() const {
    std::string names = join(y_names_);
    if (y_units_.size() == 1 && !y_units_.begin()->empty())
      return names + " (" + *y_units_.begin() + ")";
    return names;
  }

  const PlotSpec& spec_;
  std::vector<Curve> curves_;
  std::map<std::string, int> colors_;
  std::string x_label_, color_label_;
  std::vector<std::string> y_names_;
  std::set<std::string> y_units_;
  bool colored_ = false;
};

}  // namespace

PlotKind plot_kind_from_name(const std::string& name) {
  if (name == "lines") return PlotKind::lines;
  if (name == "points") return PlotKind::points;
  if (name == "linespoints") return PlotKind::linespoints;
  if (name == "band") return PlotKind::band;
  throw InputError("kind", "one of lines, points, linespoints, band", "\"" + name + "\"");
}

std::string gnuplot_script(const PlotSpec& spec, const std::string& output) {
  return ScriptBuilder(spec).build(output);
}

}  // namespace hoplab
