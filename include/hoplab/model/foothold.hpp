#pragma once
// Where a foothold lies relative to the terrain's step edges. A step edge is a riser of the
// terrain's profile (two vertices at one x, Terrain::profile()) or the edge of a gap
// (Terrain::gaps()); the models report a touchdown on a riser face or within the foot radius of
// one as edge_contact (inside a gap as in_gap), the simulated leg flags it, and the planner keeps
// its footholds a margin away from every riser and every gap.
#include "hoplab/core/terrain.hpp"
#include "hoplab/model/step_model.hpp"

namespace hoplab {

// The horizontal distance (m) from x to the nearest riser of the terrain's profile or edge of a
// gap, when it is below `limit`; +infinity when none lies that close. A foot on a riser face or
// inside a gap is at distance 0.
double riser_distance(const Terrain& terrain, double x, double limit);

// How far a foot on the ballistic `path` passes the top corners of the risers (and the edges of
// the gaps) it flies over up to time t_end: the smallest of (height above the corner) times |vx| /
// |v| (its distance from the path, the path taken as straight near the corner); +infinity when it
// passes none.
double edge_clearance(const Terrain& terrain, const BallisticPath& path, double t_end);

// The foot's flight from the apex to the touchdown of a step (the leg held at its touchdown
// offset from the CoG), for edge_clearance up to touchdown.t.
BallisticPath foot_descent(const Apex& apex, const EventState& touchdown, double g);

// The planner's swing rule (swing_clearance): whether the foot, lifted off at x, meets a step
// up. Its path is taken to rise at 45 degrees from the ground at x (the simulated leg's foot
// rises faster than it moves forward until it is well clear: the CoG rises and the swing
// retracts the leg), and it meets a riser of the profile (a gap's far edge is one) whose top
// lies less than `clearance` below that line, i.e. a riser a distance d ahead whose top is more
// than d - clearance (and 1 mm) above the ground at x. False for clearance 0 and without a
// profile. Slopes up are not looked at.
bool swing_meets_step(const Terrain& terrain, double x, double clearance);

// A foothold at least `margin` from every riser, reached by a foot that passes every step edge
// at least `path_margin` away.
bool foothold_clear(const Terrain& terrain, const Apex& apex, const EventState& touchdown, double g,
                    double margin, double path_margin);

}  // namespace hoplab
