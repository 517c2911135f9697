#pragma once
// Terrain profiles from CSV text (hop.terrain.from_csv): a header naming columns x and h (m),
// then one point per record, read per RFC 4180 (core/csv_format.hpp). read_terrain_csv
// (polyline_terrain.hpp) reads a file and hands its text to parse_terrain_csv.
#include <cstddef>
#include <string>
#include <string_view>

#include "hoplab/core/polyline_terrain.hpp"

namespace hoplab {

// Largest terrain file read (bytes); a larger one is refused before it is read.
inline constexpr std::size_t kMaxTerrainCsvBytes = std::size_t{1} << 28;  // 256 MiB

// The profile in `text`; `source` names it in errors ("PATH:LINE"). Throws InputError for a
// header without x and h (or with either twice), a row without a number in either column, or
// points the profile refuses (non-finite, decreasing x).
PolylineTerrain parse_terrain_csv(std::string_view text, const std::string& source);

}  // namespace hoplab
