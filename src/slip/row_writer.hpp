#pragma once
// Trajectory rows of the hybrid step (private to src/slip): flight and stance states, and the
// grid of sample times t_offset + j dt. Polls for Ctrl-C every 1024 rows.
#include <cmath>

#include "hoplab/core/interrupt.hpp"
#include "hoplab/model/step_model.hpp"
#include "hoplab/slip/spring.hpp"

namespace hoplab {

// Writes trajectory rows: flight and stance states, and the grid of sample times t_offset + j dt.
class RowWriter {
 public:
  RowWriter(StepRecorder* recorder, double m, double g, double l0, double alpha)
      : recorder_(recorder),
        m_(m),
        g_(g),
        l0_(l0),
        sin_a_(std::sin(alpha)),
        cos_a_(std::cos(alpha)) {
    if (recorder_) next_j_ = static_cast<long>(std::floor(recorder_->t_offset / recorder_->dt)) + 1;
  }
  bool active() const { return recorder_ != nullptr; }

  // Step-local time of the next grid sample.
  double next_sample() const { return next_j_ * recorder_->dt - recorder_->t_offset; }
  // Moves the grid past step-local time t.
  void skip_to(double t) {
    while (next_sample() <= t) ++next_j_;
  }

  void flight(double t, double x, double y, double vx, double vy) {
    double foot_x = x + l0_ * sin_a_, foot_y = y - l0_ * cos_a_;
    push(t, x, y, vx, vy, 0, foot_x, foot_y, l0_, 0.0, 0.0);
  }
  void stance(double t, double x, double y, double vx, double vy, double foot_x, double foot_y,
              const LegSpring& spring) {
    double l = std::hypot(x - foot_x, y - foot_y);
    push(t, x, y, vx, vy, 1, foot_x, foot_y, l, spring.force(l), spring.energy(l));
  }
  // Grid samples of a ballistic arc from (t0, state) strictly before t_end (minus a margin).
  void ballistic(double t0, double x0, double y0, double vx, double vy0, double t_end) {
    for (double t = next_sample(); t < t_end - event_margin; t = next_sample()) {
      double tau = t - t0;
      flight(t, x0 + vx * tau, y0 + vy0 * tau - 0.5 * g_ * tau * tau, vx, vy0 - g_ * tau);
      ++next_j_;
    }
  }

  static constexpr double event_margin = 1e-9;  // s; grid samples this close to an event drop

 private:
  void push(double t, double x, double y, double vx, double vy, double phase, double foot_x,
            double foot_y, double l, double force, double e_spring) {
    if (++rows_ % 1024 == 0) poll_interrupt();
    double e_kin = 0.5 * m_ * (vx * vx + vy * vy), e_pot = m_ * g_ * y;
    recorder_->trace->push({recorder_->t_offset + t, x, y, vx, vy, phase, foot_x, foot_y, l, force,
                            e_kin, e_pot, e_spring, e_kin + e_pot + e_spring});
  }

  StepRecorder* recorder_;
  double m_, g_, l0_, sin_a_, cos_a_;
  long next_j_ = 0;
  long rows_ = 0;
};

}  // namespace hoplab
