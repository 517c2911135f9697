#include "view_support.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "hoplab/slip/slip_model.hpp"

namespace hoplab::test {

PolylineTerrain step_down() {
  return step_terrain({{0.0, 0.0}, {1.0, -0.04}});
}

std::vector<ViewPoint> vertices(const PolylineTerrain& terrain) {
  std::vector<ViewPoint> out{{-2.0, terrain.vertices().front().h}};
  for (const TerrainVertex& v : terrain.vertices()) out.push_back({v.x, v.h});
  out.push_back({6.0, terrain.vertices().back().h});
  return out;
}

const LegSimResult& leg_run() {
  static const LegSimResult run = [] {
    LegSim sim(LegSimParams{});
    return sim.run(Apex{0, 0.5, 2.5}, 18.5 * M_PI / 180, 2, step_down());
  }();
  return run;
}

const TrajectoryResult& slip_run() {
  static const TrajectoryResult run = [] {
    HybridModel model = slip_model();
    const std::unique_ptr<StepData> data = model.make_data();
    return run_trajectory(
        model, *data, Apex{0, 0.5, 2.5}, [](int, const Apex&) { return 24.3 * M_PI / 180; }, 2,
        step_down(), 1e-3);
  }();
  return run;
}

const TrajectoryResult& failed_slip_run() {
  static const TrajectoryResult run = [] {
    HybridModel model = slip_model();
    const std::unique_ptr<StepData> data = model.make_data();
    return run_trajectory(
        model, *data, Apex{0, 0.4, 2.5}, [](int, const Apex&) { return 50 * M_PI / 180; }, 2,
        FlatTerrain(0.0), 1e-3);
  }();
  return run;
}

namespace {
HopSummary summary_of(const StepResult& step, double alpha, double dE) {
  HopSummary s;
  s.alpha = alpha;
  s.dE = dE;
  s.ok = step.ok;
  if (step.ok) s.apex_x = step.apex.x, s.apex_y = step.apex.y, s.apex_vx = step.apex.vx;
  if (!step.ok) s.failure = failure_name(step.failure);
  return s;
}

RunInput trajectory_input(const TrajectoryResult& run, double alpha,
                          std::vector<ViewPoint> terrain) {
  RunInput input;
  input.trace = &run.trace;
  for (const StepResult& step : run.steps) input.hops.push_back(summary_of(step, alpha, 0));
  input.terrain = std::move(terrain);
  input.ok = run.ok;
  input.failure = run.ok ? "" : failure_name(run.failure);
  input.reason = run.detail;
  return input;
}
}  // namespace

RunInput leg_input() {
  RunInput input;
  input.trace = &leg_run().trace;
  for (const HopRecord& hop : leg_run().hops)
    input.hops.push_back(summary_of(hop.step, hop.command.alpha, hop.command.dE));
  input.terrain = vertices(step_down());
  return input;
}

RunInput slip_input() {
  return trajectory_input(slip_run(), 24.3 * M_PI / 180, vertices(step_down()));
}

RunInput failed_input() {
  return trajectory_input(failed_slip_run(), 50 * M_PI / 180, {});
}

Joints joints_by_hand(const Trace& trace, std::size_t row, double thigh, double shank) {
  const double x = trace.column("x_body")[row], y = trace.column("y_body")[row];
  const double a1 = trace.column("phi_hip")[row];
  const double a2 = a1 + trace.column("phi_knee")[row];
  Joints j;
  j.hip = {x, y};
  j.knee = {x + thigh * std::sin(a1), y - thigh * std::cos(a1)};
  j.foot = {j.knee.x + shank * std::sin(a2), j.knee.y - shank * std::cos(a2)};
  return j;
}

std::size_t row_at(const Trace& trace, double t) {
  const std::vector<double>& times = trace.column("t");
  std::size_t best = times.size();
  for (std::size_t i = 0; i < times.size(); ++i)
    if (std::abs(times[i] - t) < 1e-7) best = i;
  EXPECT_LT(best, times.size()) << "no row at t = " << t;
  return best < times.size() ? best : 0;
}

double polyline_distance(const std::vector<ViewPoint>& line, const ViewPoint& p) {
  double best = INFINITY;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const ViewPoint a = line[i], b = line[i + 1];
    const double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
    const double s = l2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / l2, 0.0, 1.0) : 0;
    best = std::min(best, std::hypot(p.x - a.x - s * dx, p.y - a.y - s * dy));
  }
  return best;
}

std::vector<double> numbers(const std::string& text) {
  std::vector<double> out;
  const char* p = text.c_str();
  while (*p) {
    const bool start =
        std::isdigit(static_cast<unsigned char>(*p)) || *p == '-' || *p == '+' || *p == '.';
    char* end = nullptr;
    const double value = start ? std::strtod(p, &end) : 0.0;
    if (start && end != p) {
      out.push_back(value);
      p = end;
    } else {
      ++p;
    }
  }
  return out;
}

std::string Svg::element(const std::string& id) const {
  const std::size_t at = text.find("id=\"" + id + "\"");
  if (at == std::string::npos) return "";
  const std::size_t open = text.rfind('<', at);
  const std::size_t name_end = text.find_first_of(" >", open);
  const std::string tag = text.substr(open + 1, name_end - open - 1);
  const std::size_t close = text.find("</" + tag + ">", at);
  const std::size_t self_close = text.find("/>", at);
  const std::size_t first_end = text.find('>', at);
  if (self_close != std::string::npos && self_close + 1 == first_end)
    return text.substr(open, self_close + 2 - open);
  return text.substr(open, close + tag.size() + 3 - open);
}

std::string Svg::attribute(const std::string& tag, const std::string& name) {
  const std::size_t at = tag.find(" " + name + "=\"");
  if (at == std::string::npos) return "";
  const std::size_t begin = at + name.size() + 3;
  return tag.substr(begin, tag.find('"', begin) - begin);
}

std::vector<double> Svg::animated(const std::string& id, const std::string& name) const {
  const std::string e = element(id);
  const std::size_t at = e.find("attributeName=\"" + name + "\"");
  if (at == std::string::npos) return {};
  const std::size_t end = e.find("/>", at);
  return numbers(attribute(e.substr(at - 1, end - at + 1), "values"));
}

std::vector<double> Svg::key_times(const std::string& id) const {
  const std::string e = element(id);
  const std::size_t at = e.find("<animate");
  if (at == std::string::npos) return {};
  return numbers(attribute(e.substr(at, e.find("/>", at) - at), "keyTimes"));
}

double Svg::root_number(const std::string& name) const {
  const std::string root =
      text.substr(text.find("<svg"), text.find('>', text.find("<svg")) - text.find("<svg"));
  return std::stod(attribute(root, name));
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

nlohmann::json viewer_data(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"hoplab-data\">";
  const std::size_t begin = html.find(open);
  if (begin == std::string::npos) return nullptr;
  const std::size_t start = begin + open.size();
  return nlohmann::json::parse(html.substr(start, html.find("</script>", start) - start));
}

ScratchFolder::ScratchFolder(const std::string& name) {
  const char* base = std::getenv("TMPDIR");
  path_ = std::filesystem::path(base && *base ? base : "/tmp") /
          ("hoplab-view-test-" + std::to_string(getpid()) + "-" + name);
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

ScratchFolder::~ScratchFolder() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

}  // namespace hoplab::test
