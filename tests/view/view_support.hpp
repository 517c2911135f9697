#pragma once
// Shared by the view tests: short runs to draw (the ODE leg over a step down, SLIP over the same
// ground, a SLIP run that falls), the leg's joints computed by hand from q, and readers for what
// the writers produce (SVG attributes and animation values, the HTML viewer's JSON).
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hoplab/core/polyline_terrain.hpp"
#include "hoplab/core/trace.hpp"
#include "hoplab/model/trajectory.hpp"
#include "hoplab/sim/leg_sim.hpp"
#include "hoplab/view/run_scene.hpp"

namespace hoplab::test {

// Ground 0 until x = 1 m, then -4 cm.
PolylineTerrain step_down();
std::vector<ViewPoint> vertices(const PolylineTerrain& terrain);

// Two hops of the default ODE leg at alpha 18.5 deg from the apex 0.5 m at 2.5 m/s over
// step_down() (made once per test binary; about 0.1 s).
const LegSimResult& leg_run();
// The same start for SLIP at 24.3 deg, two hops over step_down().
const TrajectoryResult& slip_run();
// SLIP from 0.4 m at 50 deg: the forward speed reverses in the first stance (a failure).
const TrajectoryResult& failed_slip_run();

RunInput leg_input();   // leg_run() with its hops and ground
RunInput slip_input();  // slip_run() likewise
RunInput failed_input();

// The leg's joints from q by hand: knee = hip + L1 (sin a1, -cos a1), foot = knee + L2 (sin a2,
// -cos a2), a1 = phi_hip, a2 = phi_hip + phi_knee (the conventions of hop.leg).
struct Joints {
  ViewPoint hip, knee, foot;
};
Joints joints_by_hand(const Trace& trace, std::size_t row, double thigh, double shank);

// The last row at time t (within 1e-7 s); fails the test when none is.
std::size_t row_at(const Trace& trace, double t);

// Distance of p from a polyline (pixels or metres alike).
double polyline_distance(const std::vector<ViewPoint>& line, const ViewPoint& p);

// A minimal reader of the SVG this project writes: the opening tag of the element with an id,
// an attribute of a tag, and the values of an element's <animate attributeName=...>.
struct Svg {
  std::string text;
  std::string element(const std::string& id) const;  // from "<tag id=..." to its closing tag
  static std::string attribute(const std::string& tag, const std::string& name);
  std::vector<double> animated(const std::string& id, const std::string& attribute) const;
  std::vector<double> key_times(const std::string& id) const;
  double root_number(const std::string& name) const;  // a data-* attribute of <svg>
};
std::vector<double> numbers(const std::string& text);  // "1;2.5;3" or "1,2 3,4" -> numbers

std::string read_file(const std::filesystem::path& path);
// The JSON the HTML viewer embeds in <script id="hoplab-data">.
nlohmann::json viewer_data(const std::string& html);

// A fresh, empty folder under the temporary directory, removed with its files at the end.
class ScratchFolder {
 public:
  explicit ScratchFolder(const std::string& name);
  ~ScratchFolder();
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace hoplab::test
