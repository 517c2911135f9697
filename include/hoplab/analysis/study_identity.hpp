#pragma once
// What a study's results depend on, as JSON for its checkpoint (analysis/checkpoint.hpp): a
// checkpoint written for another terrain or model is refused instead of mixed in. A part that
// hoplab cannot compare (a C function it does not know, a userdata that is no hoplab object) is
// marked unverified(why): a journal of such a study resumes only when the caller trusts it.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hoplab/core/terrain.hpp"
#include "hoplab/model/step_model.hpp"

namespace hoplab {

// A flat terrain's height, a profile's vertices, else what the terrain says it depends on
// (Terrain::identity(): a Lua function's code and values); unverified when it says nothing.
nlohmann::json terrain_identity(const Terrain& terrain);
// The model's name and parameters.
nlohmann::json model_identity(const StepModel& model);

// The mark of a part that cannot be compared: {"unverified": why}.
nlohmann::json unverified(const std::string& why);
// Every marked part of `identity`, as "/json/pointer: why", in document order.
std::vector<std::string> unverified_parts(const nlohmann::json& identity);

}  // namespace hoplab
