// Fuzz target: hop.terrain.from_csv's parser on arbitrary text (no files), then the profile it
// builds, probed at and between its vertices.
#include <cstdint>
#include <string_view>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/terrain_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const hoplab::PolylineTerrain terrain = hoplab::parse_terrain_csv(
        std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.csv");
    for (const hoplab::TerrainVertex& v : terrain.vertices()) {
      terrain.height(v.x);
      terrain.height(v.x + 0.5);
      terrain.first_contact(hoplab::BallisticPath{v.x - 1, v.h + 1, 2, 0, 9.81}, 0, 2);
    }
  } catch (const hoplab::InputError&) {
  }
  return 0;
}
