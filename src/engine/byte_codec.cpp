#include "hoplab/engine/byte_codec.hpp"

#include <boost/crc.hpp>
#include <cstring>

namespace hoplab {
namespace {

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
bool ByteReader::boolean() {
  const std::uint8_t value = u8();
  if (value > 1) throw CodecError("a boolean byte " + std::to_string(value));
  return value == 1;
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
std::uint64_t ByteReader::count(std::size_t item_bytes) {
  const std::uint64_t n = u64();
  if (n > remaining() / (item_bytes == 0 ? 1 : item_bytes))
    throw CodecError(std::to_string(n) + " items in " + std::to_string(remaining()) + " bytes");
  return n;
}
void ByteReader::expect_end() const {
  if (!at_end()) throw CodecError(std::to_string(remaining()) + " bytes left over");
}

std::uint32_t crc32(std::string_view bytes) {
  boost::crc_32_type crc;
  crc.process_bytes(bytes.data(), bytes.size());
  return crc.checksum();
}

std::uint64_t fingerprint(std::string_view bytes) {
  std::uint64_t hash = 0xcbf29ce484222325ull;
  for (char byte : bytes) {
    hash ^= static_cast<unsigned char>(byte);
    hash *= 0x100000001b3ull;
  }
  return hash;
}

}  // namespace hoplab
