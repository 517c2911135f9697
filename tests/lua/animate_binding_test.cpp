// hop.animate and hop.view from Lua: every run shape of today is accepted, relative paths land
// under --out like CSV files (and are reported as written), the map viewer computes one run per
// cell from a model or a function, and bad input names the function, option, rule and value.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "lua_fixture.hpp"

namespace hoplab::lua {
namespace {

namespace fs = std::filesystem;

class AnimateBindingTest : public LuaTest {
 protected:
  AnimateBindingTest() {
    out_ = fs::temp_directory_path() /
           ("hoplab-animate-" + std::to_string(getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(out_);
    runtime_.context().out_dir = out_;
  }
  ~AnimateBindingTest() override { fs::remove_all(out_); }

  nlohmann::json page_data(const fs::path& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    const std::string html = text.str(), open = "id=\"hoplab-data\">";
    const std::size_t start = html.find(open) + open.size();
    return nlohmann::json::parse(html.substr(start, html.find("</script>", start) - start));
  }

  fs::path out_;
};

TEST_F(AnimateBindingTest, EveryRunShapeIsAnimatedUnderTheOutFolder) {
  // The run carries its terrain: the leg's run on the step is drawn on it unasked.
  EXPECT_EQ(eval(R"(
    ground = hop.terrain.steps{{x = 0, h = 0}, {x = 1.0, h = -0.04}}
    local run = hop.legsim{terrain = ground}:run{y = 0.5, vx = 2.5, alpha = hop.deg(18.5), steps = 2}
    local m = hop.slipic{}
    local res = m:trajectory{y = 0.5, vx = 2.5, alpha = hop.deg(18.5), steps = 2}
    local a = hop.animate{run = run, out = "leg/run.html", speed = 0.5}
    local b = hop.animate{run = m:trajectory{y = 0.5, vx = 2.5, alpha = hop.deg(18.5)},
                          out = "slipic.svg"}
    local c = hop.animate{run = res.trace, result = res, out = "slipic.html", title = "SLIPic"}
    return a .. " " .. b .. " " .. c)"),
            (out_ / "leg/run.html").string() + " " + (out_ / "slipic.svg").string() + " " +
                (out_ / "slipic.html").string());
  const auto& written = runtime_.context().written;
  ASSERT_EQ(written.size(), 3u);
  EXPECT_EQ(written[0], (out_ / "leg/run.html").string());
  const nlohmann::json leg = page_data(out_ / "leg/run.html")["run"];
  EXPECT_EQ(leg["body"], "leg");
  EXPECT_EQ(leg["speed"], 0.5);
  EXPECT_EQ(leg["hops"].size(), 2u);
  EXPECT_EQ(leg["hops"][1]["title"], "hop 2  alpha 18.5 deg");
  const nlohmann::json slipic = page_data(out_ / "slipic.html")["run"];
  EXPECT_EQ(slipic["body"], "point_mass");
  EXPECT_EQ(slipic["title"], "SLIPic");
  EXPECT_EQ(slipic["hops"][0]["detail"].get<std::string>().rfind("apex 0.", 0), 0u)
      << slipic["hops"][0]["detail"];
}

TEST_F(AnimateBindingTest, AFailedRunIsAnimatedAndMarked) {
  EXPECT_EQ(eval(R"(
    local res = hop.slip{}:trajectory{y = 0.4, vx = 2.5, alpha = hop.deg(50), steps = 2}
    hop.animate{run = res, out = "fall.html"}
    return tostring(res.ok))"),
            "false");
  const nlohmann::json run = page_data(out_ / "fall.html")["run"];
  EXPECT_FALSE(run["ok"].get<bool>());
  EXPECT_EQ(run["failure"], "reversal");
  EXPECT_FALSE(run["hops"][0]["ok"].get<bool>());
}

// Issue 24: a run whose first hop failed had an empty trace, and hop.animate said "at least one
// row, got 0 rows" instead of drawing the failure.
TEST_F(AnimateBindingTest, ARunThatFailsInItsFirstHopAnimatesItsFailure) {
  fs::create_directories(out_);
  const std::string path = (out_ / "fail.svg").string();
  EXPECT_EQ(eval("run = hop.slip{}:trajectory{y = 0.2, vx = 2.5, steps = 3,\n"
                 "  alpha = function() error('no angle for this apex') end}\n"
                 "local row = run.trace:row(1)\n"
                 "return tostring(run.ok) .. ' ' .. run.hop .. ' ' .. #run.trace .. ' ' .. "
                 "row.y .. ' ' .. row.vx .. ' ' .. row.t"),
            "false 1 1 0.2 2.5 0.0");
  EXPECT_EQ(eval("return hop.animate{run = run, out = '" + path + "'}"), path);
  EXPECT_TRUE(fs::file_size(path) > 0);
}

TEST_F(AnimateBindingTest, BadInputNamesTheFunctionOptionRuleAndValue) {
  EXPECT_EQ(error_of("hop.animate{run = 5, out = 'x.html'}"),
            "test:1: hop.animate: run must be a run (m:trajectory{...} or sim:run{...}), or a "
            "trace with result=, got 5");
  EXPECT_EQ(error_of("hop.animate{run = hop.slip{}:trajectory{y = 0.5, vx = 2.5, alpha = 0.4}, "
                     "out = 'x.png'}"),
            "test:1: hop.animate: out must be a file name ending in .html, .svg, .gif or .mp4, got "
            "\"x.png\"");
  EXPECT_EQ(error_of("hop.animate{run = hop.trace{columns = {'t', 'x', 'y', 'phase', 'foot_x', "
                     "'foot_y'}}, out = 'x.svg'}"),
            "test:1: hop.animate: run.trace must be a trace with at least one row, got 0 rows");
  EXPECT_NE(error_of("hop.animate{run = hop.slip{}:trajectory{y = 0.5, vx = 2.5, alpha = 0.4}, "
                     "out = 'x.svg', speeed = 2}")
                .find("hop.animate: unknown option speeed"),
            std::string::npos);
  EXPECT_EQ(error_of("hop.animate{run = hop.slip{}:trajectory{y = 0.5, vx = 2.5, alpha = 0.4}, "
                     "out = 'x.svg', speed = -1}"),
            "test:1: hop.animate: speed must be in (0, 100], got -1");
  fs::create_directories(out_);
  std::ofstream(out_ / "file.txt") << "a file, not a folder";
  EXPECT_EQ(error_of("hop.animate{run = hop.slip{}:trajectory{y = 0.5, vx = 2.5, alpha = 0.4}, "
                     "out = 'file.txt/x.svg'}"),
            "test:1: hop.animate: out must be a path whose folders can be made, got "
            "\"file.txt/x.svg\" (cannot write " +
                (out_ / "file.txt/x.svg").string() + ": Not a directory)");
  EXPECT_FALSE(fs::exists(out_ / "x.svg"));
  EXPECT_FALSE(fs::exists(out_ / "x.html"));
}

TEST_F(AnimateBindingTest, TheMapRunsOneFixedPointPerCell) {
  EXPECT_EQ(eval(R"(
    local m = hop.slipic{}
    sweep = hop.sweep{model = m, alpha = {hop.deg(16), hop.deg(18), hop.deg(20)}, k = {3000, 4000},
                      E = 35, y = hop.range(0.3, 0.6, 40), workers = 1}
    hop.view{trace = sweep, x = "alpha", y = "k", color = "slope", model = m, steps = 2,
             out = "map.html"}
    local calls = 0
    hop.view{trace = sweep, x = "alpha", y = "k", color = "y", out = "map2.html",
             run = function(row)
               calls = calls + 1
               if row.y ~= row.y then return nil end
               return m:trajectory{y = row.y, vx = row.vx, alpha = row.alpha, k = row.k}
             end}
    local cells = {}
    for i, a in ipairs(sweep:column("alpha")) do cells[a .. "/" .. sweep:column("k")[i]] = true end
    local count = 0
    for _ in pairs(cells) do count = count + 1 end
    return calls == count)"),
            "true");
  // One run per cell whose representative row has a fixed point (finite y), by the trace.
  const nlohmann::json data = page_data(out_ / "map.html");
  std::size_t with_apex = 0, cells = data["map"]["run_index"].size();
  for (std::size_t c = 0; c < cells; ++c) {
    const auto& rows = data["map"]["rows"][c];
    with_apex += !rows.empty() && !rows[0][3].is_null();  // column 4 is y
    EXPECT_EQ(data["map"]["run_index"][c].get<int>() >= 0, !rows.empty() && !rows[0][3].is_null());
  }
  EXPECT_GT(with_apex, 0u);
  EXPECT_EQ(data["runs"].size(), with_apex);
  EXPECT_EQ(page_data(out_ / "map2.html")["runs"].size(), with_apex);
  EXPECT_EQ(error_of("hop.view{trace = sweep, x = 'alpha', y = 'k', color = 'y', out = 'm.html', "
                     "model = hop.slip{}, max_runs = 2}"),
            "test:1: hop.view: max_runs must be >= the 6 cells with rows, one run each (or give "
            "no run=/model=), got 2");
  EXPECT_EQ(error_of("hop.view{trace = sweep, x = 'alpha', y = 'k', color = 'y', "
                     "out = 'maps/m.svg'}"),
            "test:1: hop.view: out must be a file name ending in .html, got \"maps/m.svg\"");
  EXPECT_FALSE(fs::exists(out_ / "maps")) << "no folder made for a bad name";
  EXPECT_EQ(error_of("hop.view{trace = sweep, x = 'alpha', y = 'kk', color = 'y', out = 'm.html'}"),
            "test:1: hop.view: y must be a column of the trace (alpha, k, E, y, vx, slope, "
            "stable, basin_lower, basin_upper, basin_measure, n_fixed), got \"kk\"");
}

}  // namespace
}  // namespace hoplab::lua
