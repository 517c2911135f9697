#pragma once
// Test legs for SLIPic.
#include "hoplab/leg/params.hpp"

namespace hoplab::test {

// The default leg with segment masses and inertias scaled to `scale` of the default ones and the
// total mass kept: as scale -> 0 the impact map tends to the identity (massless segments).
inline LegParams light_leg(double scale, Knee knee = Knee::forward) {
  LegParams p;
  const double total = p.total_mass();
  p.knee = knee;
  for (Segment* s : {&p.thigh, &p.shank}) {
    s->mass *= scale;
    s->inertia *= scale;
  }
  p.body_mass = total - p.thigh.mass - p.shank.mass;
  return p;
}

}  // namespace hoplab::test
