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

// The "lc rgb '#...'" of the plot line (a "$dN ..." line of the plot command) whose title is
// `title`, or of its band (filledcurves) when `band`.
std::string colour_of(const std::string& script, const std::string& title, bool band) {
  std::size_t at = 0;
  while ((at = script.find("\n", at)) != std::string::npos) {
    const std::size_t end = script.find("\n", at + 1);
    const std::string line = script.substr(at + 1, end - at - 1);
    at = end;
    if (contains(line, "title '" + title + "'") && contains(line, "filledcurves") == band) {
      const std::size_t lc = line.find("lc rgb '");
      return lc == std::string::npos ? "" : line.substr(lc + 8, 7);
    }
  }
  return "";
}

// Issue 24: the shaded basins of Fig. 3 did not share the colour of their fixed-point lines.
TEST(PlotScript, ABandTakesTheColourOfItsGroupsCurve) {
  Trace trace = sweep_like();
  PlotSpec spec;
  spec.series = {series_of(trace, "k", {"basin_lower", "basin_upper"}, PlotKind::band),
                 series_of(trace, "k", {"y"}, PlotKind::linespoints)};
  for (PlotSeries& series : spec.series) {
    series.group = "alpha";
    series.where = "stable";
  }
  spec.series[0].label = "basin";
  const std::string script = gnuplot_script(spec, "out.png");
  for (const char* group : {"alpha = 9 deg", "alpha = 11 deg"}) {
    const std::string line = colour_of(script, group, false);
    EXPECT_EQ(line.size(), 7u) << script;
    EXPECT_EQ(colour_of(script, std::string("basin, ") + group, true), line) << script;
  }
  EXPECT_NE(colour_of(script, "alpha = 9 deg", false), colour_of(script, "alpha = 11 deg", false));
}

// Curves that may lie on each other differ in colour and marker (dashes when asked).
TEST(PlotScript, SeriesGetDistinctColoursAndMarkers) {
  Trace trace = sweep_like();
  PlotSpec spec;
  spec.series = {series_of(trace, "k", {"y"}, PlotKind::linespoints),
                 series_of(trace, "k", {"basin_lower"}, PlotKind::linespoints)};
  spec.series[1].dash = "dashed";
  const std::string script = gnuplot_script(spec, "out.png");
  EXPECT_NE(colour_of(script, "y", false), colour_of(script, "basin_lower", false)) << script;
  EXPECT_TRUE(contains(script, "pt 7 ps 0.7")) << script;
  EXPECT_TRUE(contains(script, "pt 5 ps 0.7")) << script;
  EXPECT_TRUE(contains(script, "dt 2")) << script;
}

TEST(PlotRender, WritesACompletePdf) {
  TemporaryFolder folder;
  Trace trace = sweep_like();
  PlotSpec spec;
  spec.series = {series_of(trace, "k", {"y"})};
  const std::string pdf = (folder.path() / "plot.pdf").string();
  render_plot(spec, pdf);
  std::ifstream in(pdf, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.rfind("%PDF-", 0), 0u);
  EXPECT_NE(text.find("%%EOF", text.size() - 8), std::string::npos);
  EXPECT_TRUE(contains(gnuplot_script(spec, "x.pdf"), "set terminal pdfcairo size 12.5in,8.33"));
  EXPECT_EQ(folder.files(), std::vector<std::string>{"plot.pdf"});
}

// A gnuplot without the terminal (a stand-in that answers as gnuplot does) is named as such.
TEST(PlotRender, AMissingTerminalIsNamed) {
  TemporaryFolder folder;
  const fs::path fake = folder.path() / "gnuplot";
  std::ofstream(fake) << "#!/bin/sh\necho \"line 1: unknown or ambiguous terminal type; type "
                         "just 'set terminal' for a list\" >&2\nexit 1\n";
  fs::permissions(fake, fs::perms::owner_all);
  Trace trace = sweep_like();
  PlotSpec spec;
  spec.series = {series_of(trace, "k", {"y"})};
  std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  setenv("PATH", (folder.path().string() + ":" + path).c_str(), 1);
  std::string message;
  try {
    render_plot(spec, (folder.path() / "plot.pdf").string());
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  setenv("PATH", path.c_str(), 1);
  EXPECT_TRUE(contains(message, "this gnuplot has no pdfcairo terminal for ")) << message;
  EXPECT_EQ(folder.files(), std::vector<std::string>{"gnuplot"});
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
    EXPECT_TRUE(contains(e.what(), "out must be a file name ending in .png, .svg or .pdf"));
  }
}

}  // namespace
}  // namespace hoplab
