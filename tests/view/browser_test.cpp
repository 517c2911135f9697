// The HTML viewer, the map viewer and the animated SVG in a real browser: headless Chromium (the
// Debian package chromium) loads each file with no network, the test drives the page through
// its own API (hoplab.seek, hoplab.select, ...; SVG: setCurrentTime), takes a screenshot and
// checks that nothing went wrong on the page, that the page asked for no URL but itself, and
// that the leg's colour is in the screenshot where the trace says the leg is. The screenshots
// are kept in build/out/view/ (HOPLAB_TEST_OUT_DIR).
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <thread>

#include "headless_chromium.hpp"
#include "hoplab/core/gapped_terrain.hpp"
#include "hoplab/view/animation.hpp"
#include "hoplab/view/map_viewer.hpp"
#include "hoplab/view/terrain_profile.hpp"
#include "view_support.hpp"

namespace hoplab {
namespace {

namespace fs = std::filesystem;
using test::HeadlessChromium;

constexpr const char* kLegColor = "#1f5fbf";  // scene_layout.hpp's colors::leg

fs::path artefacts() {
  const fs::path folder = fs::path(HOPLAB_TEST_OUT_DIR);
  fs::create_directories(folder);
  return folder;
}

// One browser for the whole suite (the suite runs as one ctest test, view.browser); each test
// opens its own tab.
class BrowserTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (const auto chromium = HeadlessChromium::find()) {
      std::signal(SIGPIPE, SIG_IGN);
      shared_ = new HeadlessChromium(*chromium, artefacts() / "chromium.log");
    }
  }
  static void TearDownTestSuite() {
    delete shared_;
    shared_ = nullptr;
  }
  void SetUp() override {
    if (!shared_)
      GTEST_SKIP() << "chromium not found at /usr/bin/chromium or $HOPLAB_CHROMIUM (scripts/setup "
                      "installs the Debian package chromium)";
    browser_ = shared_;
  }

  // Opens `file` and checks the page loaded without errors and fetched nothing else.
  void open(const fs::path& file, int width, int height) {
    browser_->open("file://" + fs::absolute(file).string(), width, height);
    expect_clean_page(file);
  }
  void expect_clean_page(const fs::path& file) {
    EXPECT_TRUE(browser_->page_errors().empty()) << browser_->page_errors().front();
    for (const std::string& url : browser_->requested_urls())
      EXPECT_EQ(url, "file://" + fs::absolute(file).string()) << "the page asked for " << url;
  }
  test::RgbaImage screenshot(const std::string& name) {
    const std::string png = browser_->screenshot_png();
    std::ofstream(artefacts() / name, std::ios::binary) << png;
    return test::decode_png(png);
  }

  static HeadlessChromium* shared_;
  HeadlessChromium* browser_ = nullptr;
};
HeadlessChromium* BrowserTest::shared_ = nullptr;

// The middle stance row of hop 2 (on the lower ground).
std::size_t mid_stance_row(const Trace& trace) {
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < trace.row_count(); ++i)
    if (trace.column("hop")[i] == 2 && trace.column("phase")[i] >= 0.5) rows.push_back(i);
  return rows.at(rows.size() / 2);
}

ViewPoint page_pixel(const nlohmann::json& state, const char* joint) {
  return {state["canvas"]["left"].get<double>() + state[joint]["px"].get<double>(),
          state["canvas"]["top"].get<double>() + state[joint]["py"].get<double>()};
}

ViewPoint midpoint(const ViewPoint& a, const ViewPoint& b) {
  return {(a.x + b.x) / 2, (a.y + b.y) / 2};
}

TEST_F(BrowserTest, TheRunViewerDrawsTheLegWhereTheTraceSays) {
  RunInput input = test::leg_input();
  input.title = "two hops of the ODE leg over a step down";
  const fs::path page = artefacts() / "leg_run.html";
  write_animation(input, {}, page.string());
  open(page, 1000, 760);
  ASSERT_EQ(browser_->evaluate("hoplab.ready && hoplab.errors.length === 0"), true);
  const Trace& trace = test::leg_run().trace;
  const std::size_t row = mid_stance_row(trace);
  const double t = trace.column("t")[row];
  const nlohmann::json state = browser_->evaluate("hoplab.seek(" + std::to_string(t) + ")");
  ASSERT_TRUE(state.is_object()) << state;
  EXPECT_EQ(state["hop"], 2);
  EXPECT_TRUE(state["stance"].get<bool>());
  // The drawn frame is a trace row at or just before t; its joints are the trace's, by hand.
  const std::size_t shown = test::row_at(trace, state["frame_t"].get<double>());
  EXPECT_LE(t - state["frame_t"].get<double>(), 1.0 / 240 + 1e-3);
  const LegParams leg;
  const test::Joints j = test::joints_by_hand(trace, shown, leg.thigh.length, leg.shank.length);
  const double pixel = 1 / state["scale"].get<double>();
  for (auto [name, p] : {std::pair{"hip", j.hip}, {"knee", j.knee}, {"foot", j.foot}}) {
    EXPECT_NEAR(state[name]["x"].get<double>(), p.x, pixel) << name;
    EXPECT_NEAR(state[name]["y"].get<double>(), p.y, pixel) << name;
  }
  EXPECT_NEAR(state["foot"]["y"].get<double>(), -0.04, 0.003) << "the foot on the lower ground";

  const test::RgbaImage image = screenshot("leg_run_mid_stance.png");
  const auto leg_color = test::hex_color(kLegColor);
  const ViewPoint hip = page_pixel(state, "hip"), knee = page_pixel(state, "knee");
  const ViewPoint foot = page_pixel(state, "foot");
  EXPECT_TRUE(
      test::near_color(image.at(midpoint(hip, knee).x, midpoint(hip, knee).y), leg_color, 40));
  EXPECT_TRUE(
      test::near_color(image.at(midpoint(knee, foot).x, midpoint(knee, foot).y), leg_color, 40));
  // Under the stance foot is ground, and far above the body is sky: no leg there.
  const auto below = image.at(foot.x, foot.y + 25), above = image.at(hip.x, hip.y - 120);
  EXPECT_TRUE(test::near_color(below, test::hex_color(state["colors"]["ground_fill"]), 10));
  EXPECT_FALSE(test::near_color(above, leg_color, 40));

  // Playing advances the time; the hop buttons jump to the next hop's start.
  browser_->evaluate("hoplab.seek(0), hoplab.play()");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const double played = browser_->evaluate("hoplab.pause(), hoplab.state().t");
  EXPECT_GT(played, 0.05);
  const nlohmann::json next = browser_->evaluate("hoplab.seek(0), hoplab.nextHop()");
  EXPECT_EQ(next["hop"], 2);
  expect_clean_page(page);
}

TEST_F(BrowserTest, AGapIsAHoleInTheGround) {
  // The SLIP run over the step down with a 20 cm gap between its footholds, seen when the CoG
  // flies over it: below the rim, inside the gap is sky; beside it, ground.
  const TrajectoryResult& run = test::slip_run();
  const double f0 = run.steps[0].touchdown.foot_x, f1 = run.steps[1].touchdown.foot_x;
  const double middle = 0.5 * (f0 + f1);
  const GappedTerrain ground(std::make_shared<PolylineTerrain>(test::step_down()),
                             {{middle - 0.1, middle + 0.1}});
  RunInput input = test::slip_input();
  input.terrain = terrain_profile(ground, -2.0, 4.0);
  const fs::path page = artefacts() / "gap_run.html";
  write_animation(input, {}, page.string());
  open(page, 1000, 760);
  const Trace& trace = run.trace;
  std::size_t row = 0;
  while (trace.column("x")[row] < middle) ++row;
  const nlohmann::json state =
      browser_->evaluate("hoplab.seek(" + std::to_string(trace.column("t")[row]) + ")");
  ASSERT_TRUE(state.is_object()) << state;
  const test::RgbaImage image = screenshot("gap_run.png");
  // Page pixels of a point (x, y) from the CoG's, at the scene's scale (y up).
  const ViewPoint cog = page_pixel(state, "cog");
  const double scale = state["scale"].get<double>();
  auto pixel = [&](double x, double y) {
    return ViewPoint{cog.x + (x - state["cog"]["x"].get<double>()) * scale,
                     cog.y - (y - state["cog"]["y"].get<double>()) * scale};
  };
  const double below_rim = ground.height(middle - 0.2) - 0.03;
  const ViewPoint hole = pixel(middle, below_rim), beside = pixel(middle - 0.2, below_rim);
  EXPECT_TRUE(
      test::near_color(image.at(hole.x, hole.y), test::hex_color(state["colors"]["sky"]), 10));
  EXPECT_TRUE(test::near_color(image.at(beside.x, beside.y),
                               test::hex_color(state["colors"]["ground_fill"]), 10));
  expect_clean_page(page);
}

TEST_F(BrowserTest, AFailedRunEndsWithItsMark) {
  const fs::path page = artefacts() / "failed_run.html";
  write_animation(test::failed_input(), {}, page.string());
  open(page, 1000, 760);
  const nlohmann::json state = browser_->evaluate("hoplab.seek(1e9)");
  EXPECT_EQ(state["frame"].get<int>() + 1, state["frames"].get<int>()) << "the last frame";
  const test::RgbaImage image = screenshot("failed_run_end.png");
  // The red cross is drawn over the mass: its arm 5 px down and right of the CoG.
  const ViewPoint cog = page_pixel(state, "cog");
  EXPECT_TRUE(test::near_color(image.at(cog.x + 5, cog.y + 5),
                               test::hex_color(state["colors"]["failure"]), 40));
  expect_clean_page(page);
}

TEST_F(BrowserTest, TheMapViewerHoversAndOpensACellsRun) {
  Trace trace({"alpha", "k", "slope"});
  for (double a : {10.0, 12.0, 14.0})
    for (double k : {3000.0, 4000.0})
      trace.push({a * M_PI / 180, k, a == 14 && k == 4000 ? NAN : a / 10});
  MapInput input;
  input.trace = &trace;
  input.x = "alpha";
  input.y = "k";
  input.color = "slope";
  const MapGrid grid = map_grid(trace, "alpha", "k", "slope");
  input.runs.resize(grid.cells.size());
  input.runs[grid.cell_index(1, 0)] = test::leg_input();
  const fs::path page = artefacts() / "map.html";
  write_map_viewer(input, {}, page.string());
  open(page, 1000, 1100);
  EXPECT_NE(browser_->evaluate("hoplab.hover(1, 0)")
                .get<std::string>()
                .find("alpha = 0.20944 rad (12.000 deg)"),
            std::string::npos);
  EXPECT_EQ(browser_->evaluate("hoplab.select(0, 0)"), false) << "no run in this cell";
  ASSERT_EQ(browser_->evaluate("hoplab.select(1, 0)"), true);
  const nlohmann::json state = browser_->evaluate("hoplab.pause(), hoplab.seek(0.6)");
  EXPECT_EQ(state["body"], "leg");
  const nlohmann::json nan_cell = browser_->evaluate("hoplab.cell(2, 1)");
  const nlohmann::json cell = browser_->evaluate("hoplab.cell(0, 0)");
  const test::RgbaImage image = screenshot("map_cell_run.png");
  EXPECT_TRUE(test::near_color(
      image.at(nan_cell["center"]["x"].get<double>() + 8, nan_cell["center"]["y"].get<double>()),
      {208, 208, 208}, 6))
      << "a cell without a value is grey";
  EXPECT_TRUE(test::near_color(
      image.at(cell["center"]["x"].get<double>() + 8, cell["center"]["y"].get<double>()),
      {68, 1, 84}, 6))
      << "the lowest value is the first colour of the scale";
  const ViewPoint hip = page_pixel(state, "hip"), knee = page_pixel(state, "knee");
  EXPECT_TRUE(test::near_color(image.at(midpoint(hip, knee).x, midpoint(hip, knee).y),
                               test::hex_color(kLegColor), 40));
  expect_clean_page(page);
}

TEST_F(BrowserTest, TheSvgPlaysInTheBrowser) {
  const fs::path file = artefacts() / "leg_run.svg";
  write_animation(test::leg_input(), {}, file.string());
  open(file, 960, 420);
  const Trace& trace = test::leg_run().trace;
  const std::size_t row = mid_stance_row(trace);
  const double shown_time = trace.column("t")[row] - trace.column("t").front();  // speed 1
  const double left = browser_->evaluate(
      "var s = document.documentElement; s.pauseAnimations(); s.setCurrentTime(" +
      std::to_string(shown_time) + "); s.viewBox.animVal.x");
  const test::Svg svg{test::read_file(file)};
  const double scale = svg.root_number("data-scale"), margin = svg.root_number("data-margin");
  const double x0 = svg.root_number("data-x0"), top = svg.root_number("data-y-top");
  // The shown frame is the last at or before that time: find it by hand in the trace.
  const std::vector<double> key = svg.key_times("thigh");
  const double duration = svg.root_number("data-duration");
  std::size_t frame = 0;
  while (frame + 1 < key.size() && key[frame + 1] * duration <= shown_time + 1e-9) ++frame;
  const std::size_t frame_row =
      test::row_at(trace, trace.column("t").front() + key[frame] * duration);
  const LegParams leg;
  const test::Joints j = test::joints_by_hand(trace, frame_row, leg.thigh.length, leg.shank.length);
  auto pixel = [&](const ViewPoint& p) {
    return ViewPoint{margin + (p.x - x0) * scale - left, margin + (top - p.y) * scale};
  };
  const test::RgbaImage image = screenshot("leg_run_svg_mid_stance.png");
  const ViewPoint thigh = midpoint(pixel(j.hip), pixel(j.knee));
  const ViewPoint shank = midpoint(pixel(j.knee), pixel(j.foot));
  EXPECT_TRUE(test::near_color(image.at(thigh.x, thigh.y), test::hex_color(kLegColor), 40));
  EXPECT_TRUE(test::near_color(image.at(shank.x, shank.y), test::hex_color(kLegColor), 40));
  expect_clean_page(file);
}

}  // namespace
}  // namespace hoplab
