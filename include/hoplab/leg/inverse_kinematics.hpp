#pragma once
// Inverse kinematics of the planar leg: the posture that puts the foot at a CoG-relative polar
// position (alpha, l), foot - CoG = l (sin alpha, -cos alpha), alpha from the vertical positive
// with the foot ahead (docs/ARCHITECTURE.md). The knee direction is the leg's (params.knee).
//
// Closed form: foot - CoG = d1 e(a1) + d2 e(a2) with d1 = L1 - k1, d2 = L2 - k2 (kinematics.hpp),
// a two-link chain of fixed lengths, so |foot - CoG|^2 = d1^2 + d2^2 + 2 d1 d2 cos(phi_knee).
#include "hoplab/leg/params.hpp"

namespace hoplab {

struct Posture {
  Vec4 q;             // [x_body, y_body, phi_hip, phi_knee]
  double inner_knee;  // pi - |phi_knee| (rad)
};

// Reachable CoG-to-foot distances [|d1 - d2|, d1 + d2] (m); l_max is the stretched knee.
struct LegLengthRange {
  double l_min;
  double l_max;
};
LegLengthRange leg_length_range(const LegParams& p);

// Posture with the CoG at `cog`, or with the body (hip) at `body`. Throws InputError("l", ...)
// when l is outside leg_length_range, and InputError("alpha", ...) unless alpha is in
// (-pi/2, pi/2).
Posture posture_at_cog(const LegParams& p, double alpha, double l, const Vec2& cog);
// The joint angles (phi_hip, phi_knee) of that posture, the body left unplaced (the same
// values and errors, without the body's position: the flight controller's reference).
Vec2 joint_angles_at(const LegParams& p, double alpha, double l);
Posture posture_at_body(const LegParams& p, double alpha, double l, const Vec2& body);

}  // namespace hoplab
