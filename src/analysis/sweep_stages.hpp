#pragma once
// The stages of a staged sweep cell (private to src/analysis; sweep_cell.hpp computes them), each
// with its id and the typed messages its tasks take and give, and one codec per message
// (engine/byte_codec.hpp: counts and indices as integers, flags as flags, numbers bit for bit).
#include <cstdint>
#include <string_view>
#include <vector>

#include "basin_search.hpp"
#include "hoplab/analysis/return_map.hpp"
#include "hoplab/engine/cell_engine.hpp"

namespace hoplab::sweep_cell {

enum class SweepStage : std::uint32_t {
  fixed_points = 0,  // one task without input; gives a ScannedCell
  destinations = 1,  // a HeightTask per scanned height; each gives the height's label (int)
  edges = 2,         // an EdgeTask per basin edge; each gives the edge's height (double)
};

// The heights a cell scans and its fixed points there: the first stage's output, which every
// later task carries.
struct ScannedCell {
  basin_search::HeightScan scan;
  std::vector<FixedPoint> points;
};
struct HeightTask {
  ScannedCell cell;
  int height = 0;  // index into cell.scan
};
struct EdgeTask {
  ScannedCell cell;
  basin_search::EdgeBracket edge;
};

StagePayload encode(const ScannedCell& message);
StagePayload encode(const HeightTask& message);
StagePayload encode(const EdgeTask& message);
StagePayload encode_label(int label);
StagePayload encode_edge(double edge);
// CodecError when the bytes are not the message.
ScannedCell decode_scanned(std::string_view bytes);
HeightTask decode_height_task(std::string_view bytes);
EdgeTask decode_edge_task(std::string_view bytes);
int decode_label(std::string_view bytes);
double decode_edge(std::string_view bytes);

}  // namespace hoplab::sweep_cell
