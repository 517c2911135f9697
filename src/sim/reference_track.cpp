#include "hoplab/sim/reference_track.hpp"

#include <cmath>

#include "hoplab/core/errors.hpp"

namespace hoplab {

void ReferenceTrack::start(const StepModel& model, StepData& data, const Apex& apex,
                           const StepCommand& command, const Terrain& terrain, double t_start,
                           double row_dt) {
  trace_ = Trace(model.trajectory_columns());
  index_ = 0;
  if (!(apex.vx >= 0)) return;  // SLIPic runs forward only; the reference stays empty
  StepRecorder recorder{&trace_, row_dt, t_start, true};
  try {
    model.step(data, apex, command, terrain, &recorder);
  } catch (const InputError&) {
    // A command SLIPic refuses (a dE beyond its reach) leaves the reference empty: the
    // simulated hop decides on its own whether it can take it.
    trace_ = Trace(model.trajectory_columns());
  }
}

Vec2 ReferenceTrack::at(double t) {
  const std::vector<double>& time = trace_.column(0);
  // A reference step that failed at once may have a single row: nothing to interpolate.
  if (time.size() < 2 || t < time.front() || t > time.back()) return Vec2(NAN, NAN);
  while (index_ + 2 < time.size() && time[index_ + 1] < t) ++index_;
  const double t0 = time[index_], t1 = time[index_ + 1];
  const double w = t1 > t0 ? (t - t0) / (t1 - t0) : 1.0;
  const std::vector<double>&x = trace_.column(1), &y = trace_.column(2);
  return {x[index_] + w * (x[index_ + 1] - x[index_]), y[index_] + w * (y[index_ + 1] - y[index_])};
}

}  // namespace hoplab
