#pragma once
// What the planner knows of the ground (private to src/plan): with a sensing horizon, the
// profile up to that distance ahead of the CoG, and beyond it the last known height, flat; with
// terrain noise, every step of the profile (a run of vertices between two risers, so one flat
// step of a step terrain) offset in height by its own normal deviate of that standard deviation,
// the same for every plan of a planner (drawn in order from noise_seed with a 64-bit Mersenne
// Twister and the Box-Muller transform, so the same seed gives the same map on every machine).
// The truth's gaps (Terrain::gaps()) are on the map too, as far as the horizon (a gap that runs
// on beyond it cut there), with the offset heights of their edges.
// The simulation runs on the true ground; a plan is made on the map.
#include "hoplab/core/gapped_terrain.hpp"
#include "hoplab/plan/deadbeat.hpp"

namespace hoplab {

// True when the options make the planner's map differ from the ground.
bool knowledge_is_partial(const PlannerOptions& options);

// The map of `truth` for a plan from a CoG at x_cog. Throws InputError (naming the option) for
// a terrain without a profile (a Lua function: nothing to offset or cut).
GappedTerrain known_map(const Terrain& truth, const PlannerOptions& options, double x_cog);

}  // namespace hoplab
