#pragma once
// One rule per physical quantity, defined once: every C++ check, every Lua option and help()
// take the rule of a quantity from here, so an angle of attack or a gravity is accepted or
// refused alike wherever it enters.
#include "hoplab/core/rule.hpp"

namespace hoplab {

inline constexpr double kMaxGravity = 1e3;  // m/s^2 (about 100 g), beyond any legged robot

namespace rules {
// The leg's angle from the vertical at touchdown, + with the foot ahead: in (-pi/2, pi/2) rad
// (at +-pi/2 the leg would lie on the ground).
const Rule& angle_of_attack();
// Gravity: in (0, kMaxGravity] m/s^2.
const Rule& gravity();
// A mass (kg), a length (m), a stiffness (N/m or N m/rad): > 0.
const Rule& mass();
const Rule& length();
const Rule& stiffness();
// A relative or absolute integration tolerance: in (1e-15, 0.01) (below 1e-15 CVODE refuses,
// "too much accuracy requested", and every step would diverge).
const Rule& tolerance();
}  // namespace rules

}  // namespace hoplab
