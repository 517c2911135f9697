#pragma once
// The SLIP model: the hybrid step (hybrid_model.hpp) with the identity touchdown reset, the
// stance starting with the touchdown velocity at rest length; stance integrated with events
// (odeint or CVODE per SlipParams::stance).
#include "hoplab/slip/hybrid_model.hpp"
#include "hoplab/slip/slip_params.hpp"

namespace hoplab {

// Validates the parameters (InputError). Steps throw InputError for dE != 0: plain SLIP has no
// pre-compression.
HybridModel slip_model(const SlipParams& params = {});

}  // namespace hoplab
