#pragma once
// Helpers of build_run_scene (run_scene.cpp), in their own files: the leg's parameters from a
// trace's metadata, the ground profile and its check against the stance feet, the linked plots.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hoplab/core/trace.hpp"
#include "hoplab/leg/params.hpp"
#include "hoplab/view/run_scene.hpp"

namespace hoplab::detail {

std::string join(const std::vector<std::string>& names);  // "a, b, c"
std::string short_number(double value);                   // 4 significant digits: "0.0812"

// InputError("run.trace", ...) unless t is finite and non-decreasing.
void require_time_order(const std::vector<double>& t);

// The leg LegSim records in its trace metadata ("model": {"leg": {...}}); InputError("leg", ...)
// when the metadata has none.
LegParams leg_from_metadata(const nlohmann::json& metadata);

// Height of a vertex profile at x: linear between vertices, constant beyond the ends, the later
// vertex at a riser. An empty profile is flat at 0.
double ground_height(const std::vector<ViewPoint>& terrain, double x);

// The profile to draw: `terrain` checked (finite, x non-decreasing), or flat ground at 0 under
// the run when empty. InputError("terrain", ...) when a stance foot stands more than 2 cm from
// it (the run was on other ground).
std::vector<ViewPoint> checked_terrain(const std::vector<ViewPoint>& terrain,
                                       const std::vector<SceneFrame>& points);

// The plots linked to the animation: the energy split (every E_* column against t) and, over
// stance, knee torque against deflection (articulated leg) or leg force against length (point
// mass). Plot rows are taken at an even stride to at most `max_points` (phase changes kept).
std::vector<ScenePlot> linked_plots(const Trace& trace, const std::vector<SceneFrame>& frames,
                                    std::size_t max_points);

}  // namespace hoplab::detail
