// The animations of a run (view/animation.hpp) checked against the run's trace: the SVG's and the
// HTML viewer's joint positions equal the leg's joints computed by hand from q and the ODE's own
// foot and CoG columns (within a pixel), the stance foot stands on the drawn ground, every phase
// change is a frame and time runs at `speed`; failed runs are drawn to the failure; bad input is
// an InputError and leaves no file.
#include "hoplab/view/animation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>

#include "hoplab/core/errors.hpp"
#include "view_support.hpp"

namespace hoplab {
namespace {

namespace fs = std::filesystem;
using test::Svg;

// Pixel position of world point p in the SVG, through the mapping its root element declares.
ViewPoint svg_pixel(const Svg& svg, const ViewPoint& p) {
  const double s = svg.root_number("data-scale"), m = svg.root_number("data-margin");
  return {m + (p.x - svg.root_number("data-x0")) * s,
          m + (svg.root_number("data-y-top") - p.y) * s};
}

// The run times of the SVG's frames, from keyTimes and the declared timing.
std::vector<double> svg_times(const Svg& svg, const std::string& id) {
  std::vector<double> times = svg.key_times(id);
  for (double& k : times)
    k = svg.root_number("data-t0") +
        k * svg.root_number("data-duration") * svg.root_number("data-speed");
  return times;
}

Svg leg_svg(double speed = 1.0) {
  AnimationOptions options;
  options.speed = speed;
  SceneOptions scene;
  scene.frame_interval = frame_interval(AnimationFormat::svg, options);
  return Svg{svg_animation(build_run_scene(test::leg_input(), scene), options)};
}

double distance(const ViewPoint& a, const ViewPoint& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

TEST(SvgAnimation, JointsAreWhereTheTraceSaysWithinAPixel) {
  const Svg svg = leg_svg();
  const Trace& trace = test::leg_run().trace;
  const LegParams leg;
  const std::vector<double> times = svg_times(svg, "thigh");
  ASSERT_GT(times.size(), 20u);
  const auto hip_x = svg.animated("thigh", "x1"), hip_y = svg.animated("thigh", "y1");
  const auto knee_x = svg.animated("thigh", "x2"), knee_y = svg.animated("thigh", "y2");
  const auto foot_x = svg.animated("shank", "x2"), foot_y = svg.animated("shank", "y2");
  const auto cog_x = svg.animated("cog", "cx"), cog_y = svg.animated("cog", "cy");
  ASSERT_EQ(hip_x.size(), times.size());
  ASSERT_EQ(cog_y.size(), times.size());
  for (std::size_t i = 0; i < times.size(); ++i) {
    const std::size_t row = test::row_at(trace, times[i]);
    const test::Joints j = test::joints_by_hand(trace, row, leg.thigh.length, leg.shank.length);
    EXPECT_LT(distance({hip_x[i], hip_y[i]}, svg_pixel(svg, j.hip)), 1.0) << "t " << times[i];
    EXPECT_LT(distance({knee_x[i], knee_y[i]}, svg_pixel(svg, j.knee)), 1.0) << "t " << times[i];
    EXPECT_LT(distance({foot_x[i], foot_y[i]}, svg_pixel(svg, j.foot)), 1.0) << "t " << times[i];
    // The ODE's own foot and CoG (not the kinematics the drawing uses).
    const ViewPoint ode_foot{trace.column("foot_x")[row], trace.column("foot_y")[row]};
    const ViewPoint ode_cog{trace.column("cog_x")[row], trace.column("cog_y")[row]};
    EXPECT_LT(distance({foot_x[i], foot_y[i]}, svg_pixel(svg, ode_foot)), 1.0) << "t " << times[i];
    EXPECT_LT(distance({cog_x[i], cog_y[i]}, svg_pixel(svg, ode_cog)), 1.0) << "t " << times[i];
  }
}

TEST(SvgAnimation, StanceFeetStandOnTheDrawnGround) {
  const Svg svg = leg_svg();
  const Trace& trace = test::leg_run().trace;
  const std::vector<double> ground =
      test::numbers(Svg::attribute(svg.element("terrain"), "points"));
  std::vector<ViewPoint> line;
  for (std::size_t i = 2; i + 3 < ground.size(); i += 2) line.push_back({ground[i], ground[i + 1]});
  const std::vector<double> times = svg_times(svg, "shank");
  const auto foot_x = svg.animated("foot", "cx"), foot_y = svg.animated("foot", "cy");
  int stance = 0, lower = 0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const std::size_t row = test::row_at(trace, times[i]);
    if (trace.column("phase")[row] < 0.5) continue;
    ++stance;
    lower += trace.column("foot_y")[row] < -0.03;
    EXPECT_LT(test::polyline_distance(line, {foot_x[i], foot_y[i]}), 1.0) << "t " << times[i];
  }
  EXPECT_GT(stance, 4);
  EXPECT_GT(lower, 0) << "the second stance is on the lower ground";
}

TEST(SvgAnimation, EveryPhaseChangeIsAFrameAndTimeRunsAtSpeed) {
  const Trace& trace = test::leg_run().trace;
  const auto& t = trace.column("t");
  const auto& phase = trace.column("phase");
  for (double speed : {1.0, 0.25}) {
    const Svg svg = leg_svg(speed);
    const std::vector<double> times = svg_times(svg, "thigh");
    EXPECT_NEAR(times.front(), t.front(), 1e-7);
    EXPECT_NEAR(times.back(), t.back(), 1e-7);
    // The loop shows the run at `speed`, then holds the last frame for a second.
    EXPECT_NEAR(svg.root_number("data-duration"), (t.back() - t.front()) / speed + 1.0, 1e-6);
    for (std::size_t row = 1; row < t.size(); ++row) {
      if (phase[row] == phase[row - 1]) continue;
      const bool found = std::any_of(times.begin(), times.end(),
                                     [&](double f) { return std::abs(f - t[row]) < 1e-7; });
      EXPECT_TRUE(found) << "phase change at t = " << t[row] << ", speed " << speed;
    }
    // Frames 1/30 s of display apart or closer: a gap is at most that plus one trace row.
    for (std::size_t i = 1; i < times.size(); ++i)
      EXPECT_LE(times[i] - times[i - 1], speed / 30 + 1e-3 + 1e-9) << "at t = " << times[i];
  }
}

TEST(SvgAnimation, PointMassSitsOnItsSpringAndTheFootOnTheGround) {
  AnimationOptions options;
  SceneOptions scene_options;
  scene_options.frame_interval = frame_interval(AnimationFormat::svg, options);
  const Svg svg{svg_animation(build_run_scene(test::slip_input(), scene_options), options)};
  const Trace& trace = test::slip_run().trace;
  EXPECT_EQ(svg.element("thigh"), "");
  const std::vector<double> times = svg_times(svg, "spring");
  const auto mass_x = svg.animated("spring", "x1"), mass_y = svg.animated("spring", "y1");
  const auto foot_x = svg.animated("spring", "x2"), foot_y = svg.animated("spring", "y2");
  ASSERT_EQ(mass_x.size(), times.size());
  for (std::size_t i = 0; i < times.size(); ++i) {
    const std::size_t row = test::row_at(trace, times[i]);
    const ViewPoint mass{trace.column("x")[row], trace.column("y")[row]};
    const ViewPoint foot{trace.column("foot_x")[row], trace.column("foot_y")[row]};
    EXPECT_LT(distance({mass_x[i], mass_y[i]}, svg_pixel(svg, mass)), 1.0);
    EXPECT_LT(distance({foot_x[i], foot_y[i]}, svg_pixel(svg, foot)), 1.0);
    if (trace.column("phase")[row] >= 0.5) {  // stance: the foot on the ground by hand
      const double ground = foot.x < 1.0 ? 0.0 : -0.04;
      EXPECT_LT(std::abs(foot_y[i] - svg_pixel(svg, {foot.x, ground}).y), 1.0);
    }
  }
}

TEST(SvgAnimation, AFailedRunIsDrawnToItsLastRowAndMarked) {
  ASSERT_FALSE(test::failed_slip_run().ok);
  AnimationOptions options;
  const Svg svg{svg_animation(build_run_scene(test::failed_input()), options)};
  const Trace& trace = test::failed_slip_run().trace;
  const std::vector<double> times = svg_times(svg, "spring");
  EXPECT_NEAR(times.back(), trace.column("t").back(), 1e-7);
  const std::string mark = svg.element("failure");
  EXPECT_NE(mark.find("reversal: hop 1: the forward speed turned negative"), std::string::npos)
      << mark;
  EXPECT_NE(svg.element("hop-1").find("reversal"), std::string::npos);
}

TEST(HtmlViewer, EmbedsTheSameGeometryAndUsesNoNetwork) {
  AnimationOptions options;
  SceneOptions scene_options;
  scene_options.frame_interval = frame_interval(AnimationFormat::html, options);
  const std::string html = html_viewer(build_run_scene(test::leg_input(), scene_options), options);
  for (const char* remote : {"http:", "https:", "src=", "href=", "@import", "url("})
    EXPECT_EQ(html.find(remote), std::string::npos) << remote;
  const nlohmann::json data = test::viewer_data(html);
  ASSERT_TRUE(data.is_object());
  const nlohmann::json& run = data["run"];
  const Trace& trace = test::leg_run().trace;
  const auto bounds = run["bounds"].get<std::vector<double>>();
  const double metres_per_pixel = (bounds[3] - bounds[2]) / (options.height - 20);
  const LegParams leg;
  const auto t = run["t"].get<std::vector<double>>();
  for (std::size_t i = 1; i < t.size(); ++i)  // 1/240 s apart or closer, to one trace row
    EXPECT_LE(t[i] - t[i - 1], 1.0 / 240 + 1e-3 + 1e-9);
  for (std::size_t i = 0; i < t.size(); ++i) {
    const std::size_t row = test::row_at(trace, t[i]);
    const test::Joints j = test::joints_by_hand(trace, row, leg.thigh.length, leg.shank.length);
    for (auto [name, expected] : {std::pair{"hip", j.hip}, {"knee", j.knee}, {"foot", j.foot}}) {
      const ViewPoint p{run[name][2 * i].get<double>(), run[name][2 * i + 1].get<double>()};
      EXPECT_LT(distance(p, expected), metres_per_pixel) << name << " at t " << t[i];
    }
    EXPECT_EQ(run["stance"][i].get<int>(), trace.column("phase")[row] >= 0.5 ? 1 : 0);
  }
  EXPECT_EQ(run["hops"].size(), 2u);
  EXPECT_NEAR(run["hops"][1]["fx"].get<double>(), test::leg_run().hops[1].step.touchdown.foot_x,
              2e-3);
  EXPECT_EQ(run["plots"].size(), 2u);  // energy split, knee torque against deflection
  // Issue 24: the knee loop drew every hop in one colour; now one curve per stance, each with
  // values on its own hop's stance only (the x values are shared).
  const auto& knee = run["plots"][1]["curves"];
  ASSERT_EQ(knee.size(), 2u);
  EXPECT_EQ(knee[0]["name"], "hop 1");
  EXPECT_EQ(knee[1]["name"], "hop 2");
  for (std::size_t i = 0; i < knee[0]["y"].size(); ++i)
    EXPECT_FALSE(!knee[0]["y"][i].is_null() && !knee[1]["y"][i].is_null()) << i;
  for (const auto& curve : knee)
    EXPECT_TRUE(std::any_of(curve["y"].begin(), curve["y"].end(),
                            [](const auto& v) { return !v.is_null(); }));
}

TEST(HtmlViewer, DecimatesForDisplayOnlyAndKeepsEveryRowWhenAsked) {
  const Trace& trace = test::leg_run().trace;
  const std::size_t rows = trace.row_count();
  SceneOptions every;
  every.frame_interval = 0;
  const RunScene all = build_run_scene(test::leg_input(), every);
  const RunScene some = build_run_scene(test::leg_input());
  EXPECT_EQ(trace.row_count(), rows);
  std::size_t distinct = 1;
  for (std::size_t i = 1; i < rows; ++i)
    distinct += trace.column("t")[i] > trace.column("t")[i - 1] + 1e-9;
  EXPECT_EQ(all.frames.size(), distinct);
  EXPECT_LT(some.frames.size(), all.frames.size());
}

std::string input_error(const std::function<void()>& call) {
  try {
    call();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

TEST(WriteAnimation, BadInputIsAnInputErrorAndWritesNothing) {
  const test::ScratchFolder scratch("bad-input");
  const std::filesystem::path& folder = scratch.path();
  RunInput run = test::leg_input();
  const std::string html = (folder / "run.html").string();
  EXPECT_EQ(input_error([&] { write_animation(run, {}, (folder / "run.png").string()); }),
            "out must be a file name ending in .html, .svg, .gif or .mp4, got \"" +
                (folder / "run.png").string() + "\"");
  const fs::path blocked = folder / "file.txt";
  std::ofstream(blocked) << "not a folder";
  EXPECT_NE(input_error([&] {
              write_animation(run, {}, (blocked / "run.html").string());
            }).find("out must be a file in an existing folder"),
            std::string::npos);
  Trace empty(test::leg_run().trace.names());
  RunInput no_rows = run;
  no_rows.trace = &empty;
  EXPECT_EQ(input_error([&] { write_animation(no_rows, {}, html); }),
            "run.trace must be a trace with at least one row, got 0 rows");
  Trace bare = test::leg_run().trace;
  bare.metadata() = nlohmann::json::object();
  RunInput no_leg = run;
  no_leg.trace = &bare;
  EXPECT_NE(input_error([&] { write_animation(no_leg, {}, html); }).find("leg must be"),
            std::string::npos);
  RunInput flat = run;
  flat.terrain.clear();  // the second stance is 4 cm below flat ground
  EXPECT_NE(input_error([&] {
              write_animation(flat, {}, html);
            }).find("terrain must be the ground the run stood on"),
            std::string::npos);
  AnimationOptions still;
  still.speed = 0;
  EXPECT_EQ(input_error([&] { write_animation(run, still, html); }),
            "speed must be in (0, 100] (1 is real time), got 0");
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(folder)) files += entry.path() != blocked;
  EXPECT_EQ(files, 0u) << "no output and no temporary left behind";
}

TEST(WriteAnimation, WritesEachFormatWhole) {
  const test::ScratchFolder scratch("formats");
  const std::filesystem::path& folder = scratch.path();
  for (const char* name : {"run.svg", "run.html", "run.HTM"}) {
    write_animation(test::leg_input(), {}, (folder / name).string());
    const std::string text = test::read_file(folder / name);
    EXPECT_TRUE(text.rfind("</svg>\n") == text.size() - 7 ||
                text.rfind("</html>\n") == text.size() - 8)
        << name;
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(folder), fs::directory_iterator()), 3)
      << "three files and no temporary";
}

}  // namespace
}  // namespace hoplab
