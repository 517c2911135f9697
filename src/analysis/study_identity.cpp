#include "hoplab/analysis/study_identity.hpp"

#include "hoplab/plan/polyline_terrain.hpp"

namespace hoplab {

nlohmann::json terrain_identity(const Terrain& terrain) {
  double height = 0.0;
  if (terrain.flat(&height)) return {{"flat", height}};
  if (const auto* polyline = dynamic_cast<const PolylineTerrain*>(&terrain)) {
    nlohmann::json vertices = nlohmann::json::array();
    for (const TerrainVertex& v : polyline->vertices()) vertices.push_back({v.x, v.h});
    return {{"polyline", vertices}};
  }
  return {{"unknown", "a terrain hoplab cannot compare (a Lua function h(x))"}};
}

nlohmann::json model_identity(const StepModel& model) {
  return {{"model", model.name()}, {"parameters", model.parameters()}};
}

}  // namespace hoplab
