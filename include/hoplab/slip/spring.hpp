#pragma once
// Leg spring laws along the CoG-foot line: the linear SLIP spring F = k (l0 - l) (eq. 1) and the
// kinematically rectified law of a two-segment leg with a linear torsion spring c_rot in the
// knee (eq. 13-14). Forces are compressive positive (pushing the CoG away from the foot).
#include <cmath>

namespace hoplab {

enum class SpringKind { linear, rectified };

class LegSpring {
 public:
  static LegSpring linear(double k, double l0) { return LegSpring(SpringKind::linear, k, l0, 0); }
  // Segments of length s_seg; requires l0 < 2 s_seg (a bent knee at rest).
  static LegSpring rectified(double c_rot, double s_seg, double l0) {
    return LegSpring(SpringKind::rectified, c_rot, l0, s_seg);
  }

  SpringKind kind() const { return kind_; }
  double rest_length() const { return l0_; }
  // The same law (k, or c_rot and s_seg) with another rest length: SLIPic's l0+ (eq. 16).
  LegSpring with_rest_length(double l0) const { return LegSpring(kind_, stiffness_, l0, s_seg_); }
  // The rest length at which the spring, held at length l, stores `energy` >= 0 (J) with l at
  // or below rest: l + sqrt(2 E / k) (eq. 16), or for the rectified law the rest flexion
  // phi(l) - sqrt(2 E / c_rot) (eq. 13); NaN when that flexion is negative (a knee beyond
  // stretched, rest length over 2 s_seg).
  double rest_length_storing(double l, double energy) const {
    double deflection = std::sqrt(2 * energy / stiffness_);
    if (kind_ == SpringKind::linear) return l + deflection;
    double rest_flexion = knee_flexion(l) - deflection;
    return rest_flexion >= 0 ? 2 * s_seg_ * std::cos(rest_flexion / 2) : NAN;
  }

  // Eq. 13: knee flexion, 0 with the leg stretched (l = 2 s_seg).
  double knee_flexion(double l) const { return 2 * std::acos(l / (2 * s_seg_)); }

  double force(double l) const {
    if (kind_ == SpringKind::linear) return stiffness_ * (l0_ - l);
    // Eq. 14 times (l0 - l): F = c_rot (phi(l) - phi(l0)) / (s_seg sin(phi(l)/2)), with
    // sin(phi/2) = sqrt(1 - (l / 2 s_seg)^2).
    double half_chord = l / (2 * s_seg_);
    return stiffness_ * (knee_flexion(l) - phi0_) /
           (s_seg_ * std::sqrt(1 - half_chord * half_chord));
  }

  double energy(double l) const {
    if (kind_ == SpringKind::linear) return 0.5 * stiffness_ * (l0_ - l) * (l0_ - l);
    double deflection = knee_flexion(l) - phi0_;
    return 0.5 * stiffness_ * deflection * deflection;
  }

  // -dF/dl at the rest length (N/m): k, or c_rot / rectified_lever_squared(s_seg, l0).
  double stiffness_at_rest() const {
    if (kind_ == SpringKind::linear) return stiffness_;
    return stiffness_ / rectified_lever_squared(s_seg_, l0_);
  }

  // Eq. 14 at rest: the stiffness at rest of a rectified leg is c_rot / (s_seg sin(phi(l)/2))^2,
  // the knee stiffness over the squared lever arm of the leg force about the knee (m^2).
  static double rectified_lever_squared(double s_seg, double l) {
    double half_chord = l / (2 * s_seg);
    return s_seg * s_seg * (1 - half_chord * half_chord);
  }

 private:
  LegSpring(SpringKind kind, double stiffness, double l0, double s_seg)
      : kind_(kind),
        stiffness_(stiffness),
        l0_(l0),
        s_seg_(s_seg),
        phi0_(kind == SpringKind::rectified ? 2 * std::acos(l0 / (2 * s_seg)) : 0) {}

  SpringKind kind_;
  double stiffness_;  // k (N/m) or c_rot (N m/rad)
  double l0_;
  double s_seg_;
  double phi0_;  // knee flexion at rest (rectified)
};

}  // namespace hoplab
