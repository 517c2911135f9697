#pragma once
// The codecs of the engine's own values (private to src/engine), on engine/byte_codec.hpp: a
// cell's result (journal records and MPI reports), a task, and a whole study result (what rank
// 0 gives every rank).
#include <vector>

#include "hoplab/engine/byte_codec.hpp"
#include "hoplab/engine/cell_engine.hpp"

namespace hoplab::cell_codec {

// u8 status; failed: text message; done: u32 column count, the names, u64 value count, the
// values.
void write_cell(ByteWriter& out, const CellResult& cell);
CellResult read_cell(ByteReader& in);

// u64 cell, u32 stage, u32 part, text input: a task as rank 0 hands it out.
void write_task(ByteWriter& out, const CellTask& task);
CellTask read_task(ByteReader& in);

// u8 end, u64 failed cell, text message, u64 cells done, failed, resumed, u64 cell count, the
// cells.
void write_study(ByteWriter& out, const StudyResult& result);
StudyResult read_study(ByteReader& in);

}  // namespace hoplab::cell_codec
