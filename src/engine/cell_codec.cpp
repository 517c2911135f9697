#include "cell_codec.hpp"

#include <array>
#include <cstring>

namespace hoplab::cell_codec {
namespace {

constexpr std::size_t kMaxColumns = 1u << 20;  // names a cell may give (far beyond any study)

template <typename Unsigned>
void put(std::string& out, Unsigned value) {
  for (std::size_t i = 0; i < sizeof(Unsigned); ++i)
    out.push_back(static_cast<char>((value >> (8 * i)) & 0xffu));
}

template <typename Unsigned>
Unsigned get(std::string_view bytes) {
  Unsigned value = 0;
  for (std::size_t i = 0; i < sizeof(Unsigned); ++i)
    value |= static_cast<Unsigned>(static_cast<unsigned char>(bytes[i])) << (8 * i);
  return value;
}

std::array<std::uint32_t, 256> crc_table() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t n = 0; n < 256; ++n) {
    std::uint32_t c = n;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xedb88320u ^ (c >> 1) : c >> 1;
    table[n] = c;
  }
  return table;
}

}  // namespace

void ByteWriter::u32(std::uint32_t value) {
  put(bytes_, value);
}
void ByteWriter::u64(std::uint64_t value) {
  put(bytes_, value);
}
void ByteWriter::f64(double value) {
  std::uint64_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  put(bytes_, bits);
}
void ByteWriter::text(std::string_view value) {
  if (value.size() > UINT32_MAX) throw CodecError("a text of more than 4 GiB");
  u32(static_cast<std::uint32_t>(value.size()));
  bytes_.append(value);
}

std::string_view ByteReader::take(std::size_t count) {
  if (count > remaining())
    throw CodecError("needs " + std::to_string(count) + " bytes, " + std::to_string(remaining()) +
                     " left");
  std::string_view part = bytes_.substr(position_, count);
  position_ += count;
  return part;
}
std::uint8_t ByteReader::u8() {
  return static_cast<std::uint8_t>(take(1)[0]);
}
std::uint32_t ByteReader::u32() {
  return get<std::uint32_t>(take(4));
}
std::uint64_t ByteReader::u64() {
  return get<std::uint64_t>(take(8));
}
double ByteReader::f64() {
  const std::uint64_t bits = u64();
  double value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}
std::string ByteReader::text() {
  const std::uint32_t length = u32();
  return std::string(take(length));
}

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
  const std::uint64_t values = in.u64();
  if (values > in.remaining() / 8) throw CodecError(std::to_string(values) + " values");
  cell.rows.values.resize(values);
  for (double& v : cell.rows.values) v = in.f64();
  return cell;
}

void write_task(ByteWriter& out, const CellTask& task) {
  out.u64(task.cell);
  out.u32(task.stage);
  out.u32(task.part);
  out.u64(task.input.size());
  for (double v : task.input) out.f64(v);
}

CellTask read_task(ByteReader& in) {
  CellTask task;
  task.cell = static_cast<std::size_t>(in.u64());
  task.stage = in.u32();
  task.part = in.u32();
  const std::uint64_t values = in.u64();
  if (values > in.remaining() / 8) throw CodecError(std::to_string(values) + " values");
  task.input.resize(values);
  for (double& v : task.input) v = in.f64();
  return task;
}

void write_tasks(ByteWriter& out, const std::vector<CellTask>& tasks) {
  out.u32(static_cast<std::uint32_t>(tasks.size()));
  for (const CellTask& task : tasks) write_task(out, task);
}

std::vector<CellTask> read_tasks(ByteReader& in) {
  constexpr std::size_t kTaskHead = 8 + 4 + 4 + 8;  // cell, stage, part, input count
  const std::uint32_t count = in.u32();
  if (count > in.remaining() / kTaskHead) throw CodecError(std::to_string(count) + " tasks");
  std::vector<CellTask> tasks(count);
  for (CellTask& task : tasks) task = read_task(in);
  return tasks;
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
  const std::uint64_t cells = in.u64();
  if (cells > in.remaining()) throw CodecError(std::to_string(cells) + " cells");
  result.cells.reserve(cells);
  for (std::uint64_t i = 0; i < cells; ++i) result.cells.push_back(read_cell(in));
  return result;
}

std::uint32_t crc32(std::string_view bytes) {
  static const std::array<std::uint32_t, 256> table = crc_table();
  std::uint32_t c = 0xffffffffu;
  for (char byte : bytes) c = table[(c ^ static_cast<unsigned char>(byte)) & 0xffu] ^ (c >> 8);
  return c ^ 0xffffffffu;
}

std::uint64_t fingerprint(std::string_view bytes) {
  std::uint64_t hash = 0xcbf29ce484222325ull;
  for (char byte : bytes) {
    hash ^= static_cast<unsigned char>(byte);
    hash *= 0x100000001b3ull;
  }
  return hash;
}

}  // namespace hoplab::cell_codec
