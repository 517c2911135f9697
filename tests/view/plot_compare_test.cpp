// Plots that compare: group values named, rows chosen by a mask, 12 groups in 12 colours and then
// dashes, asked colours and dashes, the legend clear of the data, headroom above the highest
// point, y labels that keep every unit, and no stray legend entry in a coloured scatter plot.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "hoplab/core/errors.hpp"
#include "hoplab/view/plot.hpp"

namespace hoplab {
namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::string script_of(const PlotSeries& series, PlotSpec spec = {}) {
  spec.series = {series};
  return gnuplot_script(spec, "out.png");
}

PlotSeries series_of(const Trace& trace, const std::string& x, const std::string& y) {
  PlotSeries series;
  series.trace = &trace;
  series.x = x;
  series.y = {y};
  return series;
}

// The `lc rgb '#......'` colours of the plot command, in order.
std::vector<std::string> colours(const std::string& script) {
  std::vector<std::string> out;
  const std::string mark = "lc rgb '#";
  for (std::size_t at = script.find(mark); at != std::string::npos; at = script.find(mark, at)) {
    at += mark.size() - 1;  // at the '#'
    const std::string colour = script.substr(at, 7);
    const bool hex = colour.size() == 7 && script.compare(at + 7, 1, "'") == 0 &&
                     colour.find_first_not_of("0123456789abcdef", 1) == std::string::npos;
    if (hex) out.push_back(colour);
  }
  return out;
}

TEST(PlotCompare, GroupValuesTakeTheirNames) {
  Trace trace({"knee", "alpha", "y"});
  for (double knee : {0.0, 1.0})
    for (double alpha : {0.1, 0.2}) trace.push({knee, alpha, 0.3 + knee});
  PlotSeries series = series_of(trace, "alpha", "y");
  series.group = "knee";
  series.group_names = {{0.0, "forward"}, {1.0, "backward"}};
  const std::string script = script_of(series);
  EXPECT_TRUE(contains(script, "title 'forward'")) << script;
  EXPECT_TRUE(contains(script, "title 'backward'")) << script;
  EXPECT_FALSE(contains(script, "knee = 0")) << script;
}

TEST(PlotCompare, AMaskKeepsTheRowsItNamesAlsoWhereTheValueIsZero) {
  Trace trace({"knee", "alpha", "y"});
  trace.push({0, 0.1, 0.25});
  trace.push({1, 0.1, 0.75});
  PlotSeries series = series_of(trace, "alpha", "y");
  series.keep = {1, 0};  // knee == 0: a row a nonzero where= column could never select
  const std::string script = script_of(series);
  EXPECT_TRUE(contains(script, " 0.25\n")) << script;
  EXPECT_FALSE(contains(script, " 0.75\n")) << script;
  series.keep = {1};
  EXPECT_THROW(script_of(series), InputError);
}

TEST(PlotCompare, TwelveGroupsTakeTwelveColoursThenDashes) {
  Trace trace({"g", "x", "y"});
  for (int g = 0; g < 14; ++g)
    for (int x = 0; x < 2; ++x) trace.push({double(g), double(x), double(g + x)});
  PlotSeries series = series_of(trace, "x", "y");
  series.group = "g";
  const std::string script = script_of(series);
  const std::vector<std::string> used = colours(script);
  ASSERT_EQ(used.size(), 14u);
  EXPECT_EQ(std::set<std::string>(used.begin(), used.begin() + 12).size(), 12u);
  EXPECT_EQ(used[12], used[0]);  // the 13th takes the first colour again, dashed
  const std::size_t thirteenth = script.find("$d12 using");
  ASSERT_NE(thirteenth, std::string::npos);
  EXPECT_TRUE(contains(script.substr(thirteenth, 120), "dt 2")) << script.substr(thirteenth, 120);
  EXPECT_TRUE(contains(script.substr(script.find("$d0 using"), 120), "dt 1"));
}

TEST(PlotCompare, SeriesSetTheirColourAndDash) {
  Trace trace({"x", "y"});
  trace.push({0, 1});
  trace.push({1, 2});
  PlotSeries series = series_of(trace, "x", "y");
  series.line_color = "#123abc";
  series.dash = "dotted";
  const std::string script = script_of(series);
  EXPECT_TRUE(contains(script, "lc rgb '#123abc' dt 3")) << script;
  series.line_color = "red";
  EXPECT_TRUE(contains(script_of(series), "lc rgb '#d62728'"));
  series.line_color = "#12`x`";  // never reaches gnuplot
  EXPECT_THROW(script_of(series), InputError);
  series.line_color = "";
  series.dash = "wavy";
  EXPECT_THROW(script_of(series), InputError);
}

// Issue 24: the legend right of the plot took a third of its width; it goes below by default.
TEST(PlotCompare, TheLegendSitsBelowAndThePlotKeepsHeadroom) {
  Trace trace({"t", "y"});
  trace.push({0, 0.25});
  trace.push({1, 0.5});  // an apex at the top of the data
  const std::string script = script_of(series_of(trace, "t", "y"));
  EXPECT_TRUE(contains(script, "set key below")) << script;
  // 5 % of the span above and below: [0.2375, 0.5125].
  const std::string mark = "set yrange [";
  const std::size_t from = script.find(mark);
  ASSERT_NE(from, std::string::npos) << script;
  const std::size_t colon = script.find(':', from), end = script.find(']', from);
  ASSERT_TRUE(colon < end && end != std::string::npos) << script;
  const std::size_t low = from + mark.size();
  EXPECT_NEAR(std::stod(script.substr(low, colon - low)), 0.2375, 1e-12);
  EXPECT_NEAR(std::stod(script.substr(colon + 1, end - colon - 1)), 0.5125, 1e-12);
}

TEST(PlotCompare, CombinedYLabelsKeepTheirUnits) {
  Trace trace({"t", "y", "vx", "x"});
  trace.push({0, 1, 2, 3});
  PlotSeries mixed = series_of(trace, "t", "y");
  mixed.y = {"y", "vx"};
  EXPECT_TRUE(contains(script_of(mixed), "set ylabel 'y (m), vx (m/s)'")) << script_of(mixed);
  PlotSeries shared = series_of(trace, "t", "y");
  shared.y = {"y", "x"};
  EXPECT_TRUE(contains(script_of(shared), "set ylabel 'y, x (m)'")) << script_of(shared);
}

TEST(PlotCompare, AColouredScatterHasNoStrayLegendEntry) {
  Trace trace({"alpha", "k", "y"});
  trace.push({0.1, 3000, 0.3});
  trace.push({0.2, 4000, 0.4});
  PlotSeries scatter = series_of(trace, "alpha", "k");
  scatter.kind = PlotKind::points;
  scatter.color = "y";
  const std::string script = script_of(scatter);
  EXPECT_TRUE(contains(script, "notitle")) << script;
  EXPECT_FALSE(contains(script, "title 'k'")) << script;
}

}  // namespace
}  // namespace hoplab
