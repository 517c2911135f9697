// One SLIP step from the Fig. 2 apex through the installed headers and library; prints the next
// apex, and fails unless the energy is conserved (the step is a conservative hybrid system).
#include <cmath>
#include <cstdio>
#include <memory>

#include "hoplab/core/terrain.hpp"
#include "hoplab/slip/slip_model.hpp"

int main() {
  hoplab::SlipParams params;
  const hoplab::HybridModel model = hoplab::slip_model(params);
  const std::unique_ptr<hoplab::StepData> data = model.make_data();  // the step's workspace
  const hoplab::Apex start{0.0, 0.5, 2.5};
  hoplab::StepCommand command;
  command.alpha = 24.3 * M_PI / 180;
  const hoplab::StepResult result = model.step(*data, start, command, hoplab::FlatTerrain(0.0));
  const auto energy = [&](const hoplab::Apex& a) {
    return params.m * params.g * a.y + 0.5 * params.m * a.vx * a.vx;
  };
  std::printf("next apex %.6f m at %.6f m/s\n", result.apex.y, result.apex.vx);
  return result.ok && std::abs(energy(result.apex) - energy(start)) < 1e-8 ? 0 : 1;
}
