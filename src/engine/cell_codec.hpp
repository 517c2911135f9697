#pragma once
// Bytes of cell results, for checkpoint records and MPI messages (private to src/engine):
// little-endian integers, IEEE doubles bit for bit (so a result read back is the same number),
// length-prefixed strings. A reader that runs out of bytes or meets an impossible length throws
// CodecError; nothing is read past the end.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "hoplab/engine/cell_engine.hpp"

namespace hoplab::cell_codec {

class CodecError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ByteWriter {
 public:
  void u8(std::uint8_t value) { bytes_.push_back(static_cast<char>(value)); }
  void u32(std::uint32_t value);
  void u64(std::uint64_t value);
  void f64(double value);
  void text(std::string_view value);  // u32 length, then the bytes
  void raw(std::string_view value) { bytes_.append(value); }
  const std::string& bytes() const { return bytes_; }
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

class ByteReader {
 public:
  explicit ByteReader(std::string_view bytes) : bytes_(bytes) {}
  std::uint8_t u8();
  std::uint32_t u32();
  std::uint64_t u64();
  double f64();
  std::string text();
  std::size_t remaining() const { return bytes_.size() - position_; }
  bool at_end() const { return remaining() == 0; }

 private:
  std::string_view take(std::size_t count);
  std::string_view bytes_;
  std::size_t position_ = 0;
};

void write_cell(ByteWriter& out, const CellResult& cell);
CellResult read_cell(ByteReader& in);

// A task of a staged study (cell, stage, part, input), as rank 0 hands it out; reports name
// their task by the same bytes without the input.
void write_task(ByteWriter& out, const CellTask& task);
CellTask read_task(ByteReader& in);
// A list of tasks: u32 count, then each task. The reader refuses a count the bytes cannot hold
// before it allocates.
void write_tasks(ByteWriter& out, const std::vector<CellTask>& tasks);
std::vector<CellTask> read_tasks(ByteReader& in);

// A whole study result (every cell, the counts and how it ended), as MPI hands it to the ranks.
void write_study(ByteWriter& out, const StudyResult& result);
StudyResult read_study(ByteReader& in);

// CRC-32 (IEEE 802.3, as zlib computes it).
std::uint32_t crc32(std::string_view bytes);
// FNV-1a, 64 bits: a fingerprint of a study's identity that ranks compare.
std::uint64_t fingerprint(std::string_view bytes);

}  // namespace hoplab::cell_codec
