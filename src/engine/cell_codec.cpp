#include "cell_codec.hpp"

namespace hoplab::cell_codec {
namespace {

constexpr std::size_t kMaxColumns = 1u << 20;  // names a cell may give (far beyond any study)

}  // namespace

void write_cell(ByteWriter& out, const CellResult& cell) {
  out.u8(static_cast<std::uint8_t>(cell.status));
  if (cell.status == CellStatus::failed) out.text(cell.message);
  if (cell.status != CellStatus::done) return;
  out.u32(static_cast<std::uint32_t>(cell.rows.columns.size()));
  for (const std::string& name : cell.rows.columns) out.text(name);
  out.u64(cell.rows.values.size());
  for (double v : cell.rows.values) out.f64(v);
}

CellResult read_cell(ByteReader& in) {
  CellResult cell;
  const std::uint8_t status = in.u8();
  if (status > static_cast<std::uint8_t>(CellStatus::failed))
    throw CodecError("cell status " + std::to_string(status));
  cell.status = static_cast<CellStatus>(status);
  if (cell.status == CellStatus::failed) cell.message = in.text();
  if (cell.status != CellStatus::done) return cell;
  const std::uint32_t columns = in.u32();
  if (columns > kMaxColumns) throw CodecError(std::to_string(columns) + " columns");
  cell.rows.columns.reserve(columns);
  for (std::uint32_t c = 0; c < columns; ++c) cell.rows.columns.push_back(in.text());
  cell.rows.values.resize(in.count(8));
  for (double& v : cell.rows.values) v = in.f64();
  return cell;
}

void write_task(ByteWriter& out, const CellTask& task) {
  out.u64(task.cell);
  out.u32(task.stage);
  out.u32(task.part);
  out.text(task.input);
}

CellTask read_task(ByteReader& in) {
  CellTask task;
  task.cell = static_cast<std::size_t>(in.u64());
  task.stage = in.u32();
  task.part = in.u32();
  task.input = in.text();
  return task;
}

void write_study(ByteWriter& out, const StudyResult& result) {
  out.u8(static_cast<std::uint8_t>(result.end));
  out.u64(result.failed_cell);
  out.text(result.message);
  out.u64(result.cells_done);
  out.u64(result.cells_failed);
  out.u64(result.cells_resumed);
  out.u64(result.cells.size());
  for (const CellResult& cell : result.cells) write_cell(out, cell);
}

StudyResult read_study(ByteReader& in) {
  StudyResult result;
  const std::uint8_t end = in.u8();
  if (end > static_cast<std::uint8_t>(StudyEnd::failed))
    throw CodecError("study end " + std::to_string(end));
  result.end = static_cast<StudyEnd>(end);
  result.failed_cell = in.u64();
  result.message = in.text();
  result.cells_done = in.u64();
  result.cells_failed = in.u64();
  result.cells_resumed = in.u64();
  result.cells.resize(in.count(1));
  for (CellResult& cell : result.cells) cell = read_cell(in);
  return result;
}

}  // namespace hoplab::cell_codec
