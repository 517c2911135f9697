#pragma once
// The SLIPic CoG of one simulated hop, from the hop's start apex with the hop's command: the
// trace's cog_ref_x, cog_ref_y columns (Fig. 2). Recorded once per hop, read at each row time.
#include <cstddef>

#include "hoplab/core/terrain.hpp"
#include "hoplab/core/trace.hpp"
#include "hoplab/leg/params.hpp"
#include "hoplab/model/step_model.hpp"

namespace hoplab {

class ReferenceTrack {
 public:
  // Steps `model` (in `data`) from `apex`, rows every row_dt from the time t_start of the apex. A
  // reference that cannot run (vx < 0, or a command the model refuses) stays empty.
  void start(const StepModel& model, StepData& data, const Apex& apex, const StepCommand& command,
             const Terrain& terrain, double t_start, double row_dt);
  // The reference CoG at time t, linear between rows; NaN outside the recorded hop.
  Vec2 at(double t);

 private:
  Trace trace_{{"t", "x", "y"}};  // the model's columns, t, x, y first
  std::size_t index_ = 0;
};

}  // namespace hoplab
