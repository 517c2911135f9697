#include "hoplab/analysis/model_identity.hpp"

namespace hoplab {

nlohmann::json terrain_identity(const Terrain& terrain) {
  double height = 0.0;
  if (terrain.flat(&height)) return {{"flat", height}};
  if (const std::vector<TerrainVertex>* profile = terrain.profile()) {
    nlohmann::json vertices = nlohmann::json::array();
    for (const TerrainVertex& v : *profile) vertices.push_back({v.x, v.h});
    return {{"polyline", vertices}};
  }
  nlohmann::json own = terrain.identity();
  return own.is_null() ? unverified("a terrain without a profile or an identity") : own;
}

nlohmann::json model_identity(const StepModel& model) {
  return {{"model", model.name()}, {"parameters", model.parameters()}};
}

}  // namespace hoplab
