// Image plots (PlotKind::image): each row's cell reaches halfway to its neighbours on an uneven
// grid, cells without a colour value take their group's colour and legend name, the outline
// runs around the set, and gnuplot renders it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hoplab/core/errors.hpp"
#include "hoplab/view/plot.hpp"

namespace hoplab {
namespace {

// A 3 x 2 grid: x in {1, 2, 4} (uneven), y in {10, 20}. Value NaN where the step "failed"
// (code 1 or 2); inside = 1 on the two cells x = 1.
Trace grid_trace() {
  Trace trace({"x", "y", "value", "code", "inside"}, {"m", "m", "", "", ""});
  trace.push({1, 10, 0.5, 0, 1});
  trace.push({1, 20, 0.7, 0, 1});
  trace.push({2, 10, NAN, 1, 0});
  trace.push({2, 20, 0.9, 0, 0});
  trace.push({4, 10, NAN, 2, 0});
  trace.push({4, 20, NAN, 1, 0});
  return trace;
}

PlotSeries image_of(const Trace& trace) {
  PlotSeries s;
  s.trace = &trace;
  s.x = "x";
  s.y = {"y"};
  s.kind = PlotKind::image;
  s.color = "value";
  s.group = "code";
  s.group_names = {{1.0, "fall"}, {2.0, "reversal"}};
  s.outline = "inside";
  return s;
}

std::string script_of(const PlotSeries& series) {
  PlotSpec spec;
  spec.series = {series};
  return gnuplot_script(spec, "map.png");
}

// The lines of datablock $dN.
std::vector<std::string> block(const std::string& script, int n) {
  const std::string start = "$d" + std::to_string(n) + " << EOD\n";
  const std::size_t begin = script.find(start) + start.size();
  std::istringstream body(script.substr(begin, script.find("EOD\n", begin) - begin));
  std::vector<std::string> lines;
  for (std::string line; std::getline(body, line);) lines.push_back(line);
  return lines;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(PlotImage, CellsReachHalfwayToTheirNeighbours) {
  const Trace trace = grid_trace();
  const std::vector<std::string> filled = block(script_of(image_of(trace)), 0);
  // x y x_lo x_hi y_lo y_hi value: x = 1 spans [0.5, 1.5], x = 2 [1.5, 3], y = 10 [5, 15].
  ASSERT_EQ(filled.size(), 3u);
  EXPECT_EQ(filled[0], "1 10 0.5 1.5 5 15 0.5");
  EXPECT_EQ(filled[2], "2 20 1.5 3 15 25 0.90000000000000002");
}

TEST(PlotImage, CellsWithoutAValueTakeTheirGroupsColourAndName) {
  const Trace trace = grid_trace();
  const std::string script = script_of(image_of(trace));
  EXPECT_EQ(block(script, 1).size(), 2u);  // code 1: (2, 10) and (4, 20)
  EXPECT_EQ(block(script, 2), std::vector<std::string>{"4 10 3 5 5 15"});  // x = 4: [3, 5]
  EXPECT_TRUE(contains(script, "title 'fall'")) << script;
  EXPECT_TRUE(contains(script, "title 'reversal'")) << script;
  EXPECT_TRUE(contains(script, "lc palette")) << script;
}

TEST(PlotImage, OutlineRunsAroundTheSet) {
  const Trace trace = grid_trace();
  const std::vector<std::string> outline = block(script_of(image_of(trace)), 3);
  // The column x = 1 as one rectangle [0.5, 1.5] x [5, 25]: six unit sides (left and right
  // twice, bottom and top once), each two points and a blank line.
  ASSERT_EQ(outline.size(), 6u * 3);
  double length = 0;
  for (std::size_t i = 0; i + 1 < outline.size(); i += 3) {
    double x1, y1, x2, y2;
    std::istringstream(outline[i]) >> x1 >> y1;
    std::istringstream(outline[i + 1]) >> x2 >> y2;
    length += std::hypot(x2 - x1, y2 - y1);
  }
  EXPECT_DOUBLE_EQ(length, 2 * (1.0 + 20.0));
  EXPECT_TRUE(contains(script_of(image_of(trace)), "title 'inside'"));
}

TEST(PlotImage, TheFrameIsTheGrid) {
  const Trace trace = grid_trace();
  const std::string script = script_of(image_of(trace));
  EXPECT_TRUE(contains(script, "set xrange [0.5:5]")) << script;
  EXPECT_TRUE(contains(script, "set yrange [5:25]")) << script;
}

TEST(PlotImage, NeedsOneYColumn) {
  const Trace trace = grid_trace();
  PlotSeries two = image_of(trace);
  two.y = {"y", "value"};
  try {
    script_of(two);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "y must be one column for an image, got 2 columns");
  }
  EXPECT_EQ(plot_kind_from_name("image"), PlotKind::image);
}

TEST(PlotImage, GnuplotRendersIt) {
  char pattern[] = "/tmp/hoplab-image-XXXXXX";
  const std::filesystem::path dir = mkdtemp(pattern);
  const Trace trace = grid_trace();
  PlotSpec spec;
  spec.series = {image_of(trace)};
  const std::string path = (dir / "map.png").string();
  render_plot(spec, path);
  std::ifstream in(path, std::ios::binary);
  char header[8] = {};
  in.read(header, 8);
  EXPECT_EQ(std::string(header, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hoplab
