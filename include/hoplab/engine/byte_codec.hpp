#pragma once
// Bytes for the engine's messages, journal records and stage payloads: little-endian integers,
// IEEE doubles bit for bit (so a number read back is the same number), length-prefixed texts.
// A reader that runs out of bytes or meets an impossible length throws CodecError; nothing is
// read past the end. Each message has its own codec built from these (engine/cell_engine.hpp's
// stage payloads: a study's own, src/engine/cell_codec.hpp and messages.hpp: the engine's).
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace hoplab {

class CodecError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ByteWriter {
 public:
  void u8(std::uint8_t value) { bytes_.push_back(static_cast<char>(value)); }
  void boolean(bool value) { u8(value ? 1 : 0); }
  void u32(std::uint32_t value);
  void i32(std::int32_t value) { u32(static_cast<std::uint32_t>(value)); }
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
  bool boolean();  // 0 or 1; CodecError for any other byte
  std::uint32_t u32();
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
  std::uint64_t u64();
  double f64();
  std::string text();
  // A count of items of at least `item_bytes` each: CodecError when the bytes left cannot hold
  // them, so a damaged count never allocates.
  std::uint64_t count(std::size_t item_bytes);
  std::size_t remaining() const { return bytes_.size() - position_; }
  bool at_end() const { return remaining() == 0; }
  // CodecError unless every byte was read (a message with bytes left over is not the message).
  void expect_end() const;

 private:
  std::string_view take(std::size_t count);
  std::string_view bytes_;
  std::size_t position_ = 0;
};

// CRC-32 (IEEE 802.3, reflected, as zlib computes it; Boost.CRC's crc_32_type).
std::uint32_t crc32(std::string_view bytes);
// FNV-1a, 64 bits: a fingerprint of a study's identity that ranks compare.
std::uint64_t fingerprint(std::string_view bytes);

}  // namespace hoplab
