#pragma once
// The ground of a drawing as vertices: a terrain's exact profile (its vertices, its risers
// exact), flat ground's two ends, or any other ground sampled evenly.
#include <vector>

#include "hoplab/core/terrain.hpp"
#include "hoplab/view/run_scene.hpp"

namespace hoplab {

// Vertices over [x_min, x_max]; a sampled profile gets a vertex every `spacing` metres (at most
// 100 000 of them). InputError("terrain", ...) for an empty range.
std::vector<ViewPoint> terrain_profile(const Terrain& terrain, double x_min, double x_max,
                                       double spacing = 5e-3);

}  // namespace hoplab
