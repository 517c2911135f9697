#pragma once
// Where a foothold lies relative to the terrain's step edges. A step edge is a riser of the
// terrain's profile (two vertices at one x, Terrain::profile()); the models report a touchdown
// on a riser face or within the foot radius of one as edge_contact, the simulated leg flags it,
// and the planner keeps its footholds a margin away from every riser.
#include "hoplab/core/terrain.hpp"

namespace hoplab {

// The horizontal distance (m) from x to the nearest riser of the terrain's profile, when it is
// below `limit`; +infinity when no riser lies that close (or the terrain has no profile). A foot
// on a riser face is at distance 0.
double riser_distance(const Terrain& terrain, double x, double limit);

}  // namespace hoplab
