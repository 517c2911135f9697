#pragma once
// What a study's results depend on, as JSON for its checkpoint (analysis/checkpoint.hpp): a
// checkpoint written for another terrain or model is refused instead of mixed in.
#include <nlohmann/json.hpp>

#include "hoplab/core/terrain.hpp"
#include "hoplab/model/step_model.hpp"

namespace hoplab {

// A flat terrain's height, a polyline's vertices; a terrain that is neither (a Lua function
// h(x)) is named as such and cannot be compared.
nlohmann::json terrain_identity(const Terrain& terrain);
// The model's name and parameters.
nlohmann::json model_identity(const StepModel& model);

}  // namespace hoplab
