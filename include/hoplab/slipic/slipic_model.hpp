#pragma once
// SLIPic (paper sec. II.G): the SLIP hybrid step (slip/hybrid_model.hpp) whose touchdown reset
// is the leg's impact map and the pre-compression (impact_compensation.hpp). Stance with rest
// length l0+, lift-off when the leg is back at l0+. Conservative: the apex energy changes by the
// commanded dE alone. A step's command.k is the stance stiffness (and sets dl), command.dE the
// extra pre-compression energy; its result has dl, loss (J) and l0_stance = l0+. Steps throw
// InputError for dE < -loss, a dE > 0 beyond the leg's reach, or a rectified l0+ >= 2 s_seg.
#include "hoplab/slip/hybrid_model.hpp"
#include "hoplab/slipic/slipic_params.hpp"

namespace hoplab {

// Validates the parameters (InputError). Trajectory rows: the SLIP columns; E_kin is the CoG's
// kinetic energy, E_spring includes the pre-compression (at touchdown a pre-impact flight row
// and a post-impact stance row share the time).
HybridModel slipic_model(const SlipicParams& params = {});

// The parameters of a model made by slipic_model, or nullptr for any other model.
const SlipicParams* slipic_params(const StepModel& model);

}  // namespace hoplab
