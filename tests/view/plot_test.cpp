// Plots (core/plot.hpp): the gnuplot script's labels and data, and rendering through gnuplot
// with atomic output.
#include "hoplab/view/plot.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "hoplab/core/errors.hpp"

namespace hoplab {
namespace {

namespace fs = std::filesystem;

// A sweep-like trace: alpha (rad) groups, a stable flag, a basin band.
Trace sweep_like() {
  Trace trace({"alpha", "k", "y", "stable", "basin_lower", "basin_upper"},
              {"rad", "N/m", "m", "", "m", "m"});
  for (double alpha : {9.0, 11.0})
    for (double k : {1000.0, 2000.0, 3000.0}) {
      trace.push({alpha * M_PI / 180, k, 0.3, 1, 0.29, 0.5});
      trace.push({alpha * M_PI / 180, k, 0.5, 0, NAN, NAN});
    }
  return trace;
}

PlotSeries series_of(const Trace& trace, const std::string& x, std::vector<std::string> y,
                     PlotKind kind = PlotKind::lines) {
  PlotSeries series;
  series.trace = &trace;
  series.x = x;
  series.y = std::move(y);
  series.kind = kind;
  return series;
}

std::string script_of(const PlotSeries& series) {
  PlotSpec spec;
  spec.series = {series};
  return gnuplot_script(spec, "out.png");
}

std::string input_error(const PlotSeries& series) {
  try {
    script_of(series);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

class TemporaryFolder {
 public:
  TemporaryFolder() {
    std::string pattern = (fs::temp_directory_path() / "hoplab-plot-test-XXXXXX").string();
    path_ = mkdtemp(pattern.data());
  }
  ~TemporaryFolder() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }
  std::vector<std::string> files() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(path_))
      names.push_back(entry.path().filename().string());
    return names;
  }

 private:
  fs::path path_;
};

TEST(PlotScript, LabelsAxesWithUnitsAndAnglesInDegrees) {
  Trace trace = sweep_like();
  PlotSeries series = series_of(trace, "k", {"y"});
  series.group = "alpha";
  series.where = "stable";
  std::string script = script_of(series);
  EXPECT_TRUE(contains(script, "set xlabel 'k (N/m)'")) << script;
  EXPECT_TRUE(contains(script, "set ylabel 'y (m)'")) << script;
  EXPECT_TRUE(contains(script, "title 'alpha = 9 deg'")) << script;
  EXPECT_TRUE(contains(script, "title 'alpha = 11 deg'")) << script;
  // where= keeps the stable rows only: y = 0.5 (unstable) is not in the data.
  EXPECT_FALSE(contains(script, " 0.5\n")) << script;
  EXPECT_TRUE(contains(script, "1000 0.29999999999999999\n")) << script;

  series.x = "alpha";
  series.group = "";
  std::string in_degrees = script_of(series);
  EXPECT_TRUE(contains(in_degrees, "set xlabel 'alpha (deg)'")) << in_degrees;
  EXPECT_TRUE(contains(in_degrees, "\n9 0.29999999999999999\n")) << in_degrees;
}

TEST(PlotScript, BandsAndBadColumnsAreChecked) {
  Trace trace = sweep_like();
  PlotSeries band = series_of(trace, "k", {"basin_lower", "basin_upper"}, PlotKind::band);
  EXPECT_TRUE(contains(script_of(band), "with filledcurves"));
  band.y = {"basin_lower"};
  EXPECT_EQ(input_error(band), "y must be two columns {lower, upper} for a band, got 1 columns");
  PlotSeries unknown = series_of(trace, "k", {"vy"});
  EXPECT_EQ(input_error(unknown),
            "y must be a column of the trace (alpha, k, y, stable, basin_lower, "
            "basin_upper), got \"vy\"");
  Trace empty({"k", "basin_lower"});
  empty.push({1.0, NAN});
  PlotSeries nothing = series_of(empty, "k", {"basin_lower"});
  EXPECT_TRUE(contains(input_error(nothing), "y must be columns with finite values"));
}

TEST(PlotRender, WritesPngAndSvg) {
  TemporaryFolder folder;
  Trace trace = sweep_like();
  PlotSpec spec;
  spec.series = {series_of(trace, "k", {"y"}, PlotKind::points)};
  spec.series[0].group = "alpha";
  spec.title = "a title\nwith two lines";
  std::string png = (folder.path() / "plot.png").string();
  render_plot(spec, png);
  std::ifstream in(png, std::ios::binary);
  char header[8] = {};
  in.read(header, 8);
  EXPECT_EQ(std::string(header, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  std::string svg = (folder.path() / "plot.svg").string();
  render_plot(spec, svg);
  std::ifstream svg_in(svg);
  std::string text((std::istreambuf_iterator<char>(svg_in)), std::istreambuf_iterator<char>());
  EXPECT_TRUE(contains(text, "<svg")) << text.substr(0, 200);
  std::vector<std::string> files = folder.files();
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{"plot.png", "plot.svg"}));  // no temporaries
}

TEST(PlotRender, FailuresLeaveNoFile) {
  TemporaryFolder folder;
  Trace trace = sweep_like();
  PlotSpec spec;
  spec.series = {series_of(trace, "k", {"y"})};
  std::string png = (folder.path() / "plot.png").string();

  std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  setenv("PATH", folder.path().c_str(), 1);  // no gnuplot there
  std::string message;
  try {
    render_plot(spec, png);
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  setenv("PATH", path.c_str(), 1);
  EXPECT_TRUE(contains(message, "gnuplot not found")) << message;
  EXPECT_TRUE(folder.files().empty());

  spec.yrange = std::array<double, 2>{1, 1};  // gnuplot refuses an empty y range
  message.clear();
  try {
    render_plot(spec, png);
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  EXPECT_TRUE(contains(message, "gnuplot failed")) << message;
  EXPECT_TRUE(folder.files().empty());

  try {
    render_plot(spec, (folder.path() / "plot.jpg").string());
    ADD_FAILURE() << "no error for .jpg";
  } catch (const InputError& e) {
    EXPECT_TRUE(contains(e.what(), "out must be a file name ending in .png or .svg"));
  }
}

}  // namespace
}  // namespace hoplab
