#pragma once
// The identities of a study's terrain and models (engine/study_identity.hpp), so a checkpoint
// written for another terrain or model is refused.
#include <nlohmann/json.hpp>

#include "hoplab/core/terrain.hpp"
#include "hoplab/engine/study_identity.hpp"
#include "hoplab/model/step_model.hpp"

namespace hoplab {

// A flat terrain's height, a profile's vertices, else what the terrain says it depends on
// (Terrain::identity(): a Lua function's code and values); unverified when it says nothing.
nlohmann::json terrain_identity(const Terrain& terrain);
// The model's name and parameters.
nlohmann::json model_identity(const StepModel& model);

}  // namespace hoplab
