// The gnuplot script of a PlotSpec: data as inline datablocks, one per curve.
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "hoplab/core/errors.hpp"
#include "hoplab/view/plot.hpp"
#include "hoplab/view/plot_style.hpp"
#include "image_cells.hpp"

namespace hoplab {
namespace {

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

// The columns of one series, found and checked.
struct SeriesColumns {
  Column x;
  std::vector<Column> ys;
  std::optional<Column> where, group, color;
};

// The lowest and highest value drawn on the y axis.
struct Span {
  double lo = INFINITY, hi = -INFINITY;
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return !(lo <= hi); }
};

class ScriptBuilder {
 public:
  explicit ScriptBuilder(const PlotSpec& spec) : spec_(spec) {}

  std::string build(const std::string& output) {
    if (spec_.series.empty()) throw InputError("y", "at least one series to plot", "none");
    for (const PlotSeries& series : spec_.series) add_series(series);
    std::vector<const Curve*> drawn;
    for (const Curve& curve : curves_)
      if (curve.has_points) drawn.push_back(&curve);
    if (drawn.empty())
      throw InputError("y", "columns with finite values to plot", "no finite point (after where=)");
    std::ostringstream s;
    s << preamble(output);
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
  std::string preamble(const std::string& output) const {
    std::ostringstream s;
    auto ends = [&](const char* suffix) {
      const std::size_t n = std::char_traits<char>::length(suffix);
      return output.size() >= n && output.compare(output.size() - n, n, suffix) == 0;
    };
    const bool svg = ends(".svg");
    if (ends(".pdf"))  // a vector page for papers: 72 pixels an inch, so it looks as the PNG
      s << "set terminal pdfcairo size " << number_text(spec_.width / 72.0) << "in,"
        << number_text(spec_.height / 72.0) << "in noenhanced font 'Sans,12'\n";
    else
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
    else if (!image_x_.empty())  // an image fills the frame
      s << "set xrange [" << number_text(image_x_.lo) << ":" << number_text(image_x_.hi) << "]\n";
    s << y_range();
    return s.str();
  }

  // The asked range, or the data's with 5 % headroom on each side, so no point sits on the
  // frame (an apex at exactly the top of the data was clipped).
  std::string y_range() const {
    double lo, hi;
    if (spec_.yrange) {
      lo = (*spec_.yrange)[0];
      hi = (*spec_.yrange)[1];
    } else if (!image_y_.empty()) {
      lo = std::min(image_y_.lo, span_.lo);
      hi = std::max(image_y_.hi, span_.hi);
    } else if (!span_.empty()) {
      const double margin = span_.hi > span_.lo ? 0.05 * (span_.hi - span_.lo)
                                                : std::max(0.05 * std::abs(span_.hi), 1e-3);
      lo = span_.lo - margin;
      hi = span_.hi + margin;
    } else {
      return "";
    }
    return "set yrange [" + number_text(lo) + ":" + number_text(hi) + "]\n";
  }

  SeriesColumns columns_of(const PlotSeries& series) {
    if (!series.trace) throw InputError("trace", "a trace", "none");
    const Trace& trace = *series.trace;
    const bool degrees = spec_.degrees;
    SeriesColumns c{find_column(trace, series.x, "x", degrees), {}, {}, {}, {}};
    if (x_label_.empty()) x_label_ = c.x.label();
    if (series.y.empty()) throw InputError("y", "one or more column names", "none");
    if (series.kind == PlotKind::band && series.y.size() != 2)
      throw InputError("y", "two columns {lower, upper} for a band",
                       std::to_string(series.y.size()) + " columns");
    if (series.kind == PlotKind::image && series.y.size() != 1)
      throw InputError("y", "one column for an image",
                       std::to_string(series.y.size()) + " columns");
    for (const auto& name : series.y) c.ys.push_back(find_column(trace, name, "y", degrees));
    for (const Column& y : c.ys)
      if (std::none_of(y_columns_.begin(), y_columns_.end(),
                       [&](const Column& known) { return known.name == y.name; }))
        y_columns_.push_back(y);
    if (!series.keep.empty() && series.keep.size() != trace.row_count())
      throw InputError("where", "one flag per row (" + std::to_string(trace.row_count()) + ")",
                       std::to_string(series.keep.size()));
    if (!series.where.empty()) c.where = find_column(trace, series.where, "where", false);
    if (!series.group.empty()) c.group = find_column(trace, series.group, "group", degrees);
    if (!series.color.empty()) {
      c.color = find_column(trace, series.color, "color", degrees);
      colored_ = true;
      color_label_ = c.color->label();
    }
    return c;
  }

  static bool kept(const PlotSeries& series, const SeriesColumns& c, std::size_t row) {
    if (!series.keep.empty() && !series.keep[row]) return false;
    return !c.where || (std::isfinite(c.where->at(row)) && c.where->at(row) != 0);
  }

  // The distinct group values of the rows kept (one NaN, standing for all, without group=).
  static std::vector<double> groups_of(const PlotSeries& series, const SeriesColumns& c) {
    if (!c.group) return {NAN};
    std::set<double> values;
    for (std::size_t row = 0; row < series.trace->row_count(); ++row)
      if (kept(series, c, row) && std::isfinite(c.group->at(row))) values.insert(c.group->at(row));
    return {values.begin(), values.end()};
  }

  void add_series(const PlotSeries& series) {
    if (series.kind == PlotKind::image) return add_image(series);
    const SeriesColumns c = columns_of(series);
    const bool band = series.kind == PlotKind::band;
    for (double g : groups_of(series, c))
      for (std::size_t y = 0; y < (band ? 1 : c.ys.size()); ++y) {  // a band is one curve
        Curve curve = curve_data(series, c, g, y);
        curve.style = curve_style(series, c, y, g);
        if (series.legend && !(c.color && series.label.empty()))
          curve.title = curve_title(series, c, y, group_text(series, c, g));
        curves_.push_back(std::move(curve));
      }
  }

  // An image: a rectangle per kept row on the grid of the distinct x and y values, filled by
  // color= where it is finite, else by the category of group=, and the outline of the cells
  // where outline= is nonzero.
  void add_image(const PlotSeries& series) {
    const SeriesColumns c = columns_of(series);
    std::optional<Column> outline;
    if (!series.outline.empty())
      outline = find_column(*series.trace, series.outline, "outline", false);
    const std::size_t n = series.trace->row_count();
    std::vector<double> xs(n), ys(n);
    std::vector<std::size_t> rows;
    for (std::size_t row = 0; row < n; ++row) {
      xs[row] = c.x.at(row);
      ys[row] = c.ys[0].at(row);
      if (kept(series, c, row) && std::isfinite(xs[row]) && std::isfinite(ys[row]))
        rows.push_back(row);
    }
    const std::vector<view_detail::ImageCell> cells = view_detail::image_cells(xs, ys, rows);
    Curve filled;
    std::map<double, Curve> categories;
    std::ostringstream data;
    for (const view_detail::ImageCell& cell : cells) {
      const std::string box = number_text(cell.x) + " " + number_text(cell.y) + " " +
                              number_text(cell.x_lo) + " " + number_text(cell.x_hi) + " " +
                              number_text(cell.y_lo) + " " + number_text(cell.y_hi);
      image_x_.add(cell.x_lo);
      image_x_.add(cell.x_hi);
      image_y_.add(cell.y_lo);
      image_y_.add(cell.y_hi);
      if (c.color && std::isfinite(c.color->at(cell.row))) {
        data << box << " " << number_text(c.color->at(cell.row)) << "\n";
        filled.has_points = true;
      } else if (!c.group || std::isfinite(c.group->at(cell.row))) {
        Curve& category = categories[c.group ? c.group->at(cell.row) : NAN];
        category.data += box + "\n";
        category.has_points = true;
      }
    }
    filled.data = data.str();
    filled.style = "using 1:2:3:4:5:6:7 with boxxyerror fs solid 1.0 border lw 0.5 lc palette";
    curves_.push_back(std::move(filled));
    for (auto& [value, category] : categories) {
      const std::string key = std::to_string(series_index(series)) + ":image=" + number_text(value);
      category.style =
          "using 1:2:3:4:5:6 with boxxyerror fs solid 1.0 border lw 0.5 " +
          line_color_option(c.group ? "" : series.line_color, curve_index(key), "line_color");
      if (series.legend)
        category.title = c.group ? group_text(series, c, value)
                                 : (series.label.empty() ? c.ys[0].name : series.label);
      curves_.push_back(std::move(category));
    }
    if (outline) add_outline(series, cells, *outline);
  }

  void add_outline(const PlotSeries& series, const std::vector<view_detail::ImageCell>& cells,
                   const Column& outline) {
    std::vector<char> inside;
    for (const view_detail::ImageCell& cell : cells)
      inside.push_back(std::isfinite(outline.at(cell.row)) && outline.at(cell.row) != 0);
    Curve curve;
    for (const auto& s : view_detail::outline_segments(cells, inside))
      curve.data += number_text(s[0]) + " " + number_text(s[1]) + "\n" + number_text(s[2]) + " " +
                    number_text(s[3]) + "\n\n";
    curve.has_points = !curve.data.empty();
    curve.style = "using 1:2 with lines lw 2 " + line_color_option("black", 0, "line_color");
    if (series.legend) curve.title = outline.name;
    curves_.push_back(std::move(curve));
  }

  // The rows of group g (all without group=) for y column `y` (both for a band).
  Curve curve_data(const PlotSeries& series, const SeriesColumns& c, double g, std::size_t y) {
    const bool band = series.kind == PlotKind::band;
    Curve curve;
    std::ostringstream data;
    // A row left out breaks the curve unless it shares x with a point on either side (an
    // unstable fixed point next to a stable one of the same sweep cell).
    std::optional<double> last_x;
    std::vector<double> gap_x;
    for (std::size_t row = 0; row < series.trace->row_count(); ++row) {
      if (c.group && c.group->at(row) != g) continue;
      std::vector<double> values = {c.x.at(row), c.ys[band ? 0 : y].at(row)};
      if (band) values.push_back(c.ys[1].at(row));
      if (c.color) values.push_back(c.color->at(row));
      const bool finite =
          kept(series, c, row) &&
          std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
      if (!finite) {
        gap_x.push_back(values[0]);
        continue;
      }
      if (last_x && std::any_of(gap_x.begin(), gap_x.end(),
                                [&](double gx) { return gx != *last_x && gx != values[0]; }))
        data << "\n";
      gap_x.clear();
      for (std::size_t v = 0; v < values.size(); ++v)
        data << (v ? " " : "") << number_text(values[v]);
      data << "\n";
      span_.add(values[1]);
      if (band) span_.add(values[2]);
      last_x = values[0];
      curve.has_points = true;
    }
    curve.data = data.str();
    return curve;
  }

  std::string curve_style(const PlotSeries& series, const SeriesColumns& c, std::size_t y,
                          double g) {
    const PlotSeries& owner = colour_series(series);  // a band: its curve's colours
    const std::string key = std::to_string(series_index(owner)) + ":" +
                            (c.group ? series.group + "=" + number_text(g)
                                     : (&owner == &series ? c.ys[y].name : owner.y[0]));
    const std::size_t index = curve_index(key);
    const std::string paint =
        c.color ? "lc palette" : line_color_option(series.line_color, index, "line_color");
    const std::string dash = dash_option(series.dash, index, "dash");
    const std::string using_ =
        series.kind == PlotKind::band || c.color ? "using 1:2:3" : "using 1:2";
    switch (series.kind) {
      case PlotKind::lines:
        return using_ + " with lines lw 2 " + paint + " " + dash;
      case PlotKind::points:
        return using_ + " with points " + marker(index) + " ps 0.9 " + paint;
      case PlotKind::linespoints:
        return using_ + " with linespoints lw 2 " + marker(index) + " ps 0.7 " + paint + " " + dash;
      case PlotKind::band:
        return "using 1:2:3 with filledcurves fs transparent solid 0.25 noborder " + paint;
      case PlotKind::image:
        break;  // add_image
    }
    return using_;
  }

  // "group = value unit", or the name label= gives that value.
  static std::string group_text(const PlotSeries& series, const SeriesColumns& c, double g) {
    if (!c.group) return "";
    auto named = series.group_names.find(g);
    if (named != series.group_names.end()) return named->second;
    return c.group->name + " = " + legend_number(g) + (c.group->unit.empty() ? "" : " ") +
           c.group->unit;
  }

  // "label", "label column" for one of several columns, then ", group"; a single unlabelled
  // column in groups is named by its group alone.
  static std::string curve_title(const PlotSeries& series, const SeriesColumns& c, std::size_t y,
                                 const std::string& group) {
    const bool band = series.kind == PlotKind::band;
    std::string title = series.label;
    if (title.empty())
      title = band ? c.ys[0].name + " .. " + c.ys[1].name : c.ys[y].name;
    else if (!band && c.ys.size() > 1)
      title += " " + c.ys[y].name;
    if (group.empty()) return title;
    if (series.label.empty() && !band && c.ys.size() == 1) return group;
    return title + ", " + group;
  }

  std::size_t series_index(const PlotSeries& series) const {
    return static_cast<std::size_t>(&series - spec_.series.data());
  }

  // The series whose colours a series takes: a band its curve's (the first curve series of the
  // same trace and group column: a basin shaded in its fixed-point line's colour), any other
  // series its own.
  const PlotSeries& colour_series(const PlotSeries& series) const {
    if (series.kind != PlotKind::band) return series;
    for (const PlotSeries& other : spec_.series)
      if (other.kind != PlotKind::band && other.kind != PlotKind::image &&
          other.trace == series.trace && other.group == series.group && !other.y.empty())
        return other;
    return series;
  }

  // Filled circle, square, triangle, diamond: curves that share a colour or lie on each other
  // keep apart by their markers.
  static std::string marker(std::size_t index) {
    static const int kTypes[] = {7, 5, 9, 13};
    return "pt " + std::to_string(kTypes[index % 4]);
  }

  std::string key_command() const {
    const std::string& key = spec_.key;
    if (key == "off") return "unset key";
    // Below: a gap above the rows keeps them clear of the x label.
    if (key == "below" || (colored_ && key == "outside")) return "set key below height 1.5";
    if (key == "outside") return "set key outside right top";
    for (const char* corner : {"top right", "top left", "bottom right", "bottom left"})
      if (key == corner) return "set key inside " + key + " box opaque";
    throw InputError("key",
                     "one of \"outside\", \"top right\", \"top left\", \"bottom right\", "
                     "\"bottom left\", \"below\", \"off\"",
                     "\"" + key + "\"");
  }

  std::size_t curve_index(const std::string& key) {
    auto it = curve_indices_.find(key);
    if (it != curve_indices_.end()) return it->second;
    const std::size_t index = curve_indices_.size();
    curve_indices_[key] = index;
    return index;
  }

  // "y (m)" for one unit, "y, vx (m/s)" when they share one, "y (m), vx (m/s)" otherwise.
  std::string y_label() const {
    std::set<std::string> units;
    for (const Column& y : y_columns_) units.insert(y.unit);
    std::vector<std::string> names;
    for (const Column& y : y_columns_) names.push_back(units.size() == 1 ? y.name : y.label());
    const std::string text = join(names);
    if (units.size() == 1 && !units.begin()->empty()) return text + " (" + *units.begin() + ")";
    return text;
  }

  const PlotSpec& spec_;
  std::vector<Curve> curves_;
  std::map<std::string, std::size_t> curve_indices_;
  std::string x_label_, color_label_;
  std::vector<Column> y_columns_;
  Span span_, image_x_, image_y_;
  bool colored_ = false;
};

}  // namespace

PlotKind plot_kind_from_name(const std::string& name) {
  if (name == "lines") return PlotKind::lines;
  if (name == "points") return PlotKind::points;
  if (name == "linespoints") return PlotKind::linespoints;
  if (name == "band") return PlotKind::band;
  if (name == "image") return PlotKind::image;
  throw InputError("kind", "one of lines, points, linespoints, band, image", "\"" + name + "\"");
}

std::string gnuplot_script(const PlotSpec& spec, const std::string& output) {
  return ScriptBuilder(spec).build(output);
}

}  // namespace hoplab
