// The engine's byte codec (engine/byte_codec.hpp): CRC-32 is the IEEE 802.3 checksum (its
// published check value), so journals written with the former hand-written table stay readable;
// numbers come back bit for bit; a reader refuses bytes that are not what it reads.
#include "hoplab/engine/byte_codec.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

namespace hoplab {
namespace {

TEST(ByteCodecTest, Crc32GivesTheCheckValueOfIeee8023) {
  // The check value of CRC-32/ISO-HDLC (zlib's crc32): "123456789" -> 0xCBF43926.
  EXPECT_EQ(crc32("123456789"), 0xCBF43926u);
  EXPECT_EQ(crc32(""), 0u);
  // One more published value: zlib's crc32 of "The quick brown fox jumps over the lazy dog".
  EXPECT_EQ(crc32("The quick brown fox jumps over the lazy dog"), 0x414FA339u);
}

TEST(ByteCodecTest, ValuesComeBackBitForBit) {
  const std::vector<double> numbers{-0.0, NAN, INFINITY, 5e-324, 0.1};
  ByteWriter out;
  out.u8(200);
  out.boolean(true);
  out.i32(-7);
  out.u64(1ull << 40);
  for (double v : numbers) out.f64(v);
  out.text(std::string("a\0b", 3));
  ByteReader in(out.bytes());
  EXPECT_EQ(in.u8(), 200);
  EXPECT_TRUE(in.boolean());
  EXPECT_EQ(in.i32(), -7);
  EXPECT_EQ(in.u64(), 1ull << 40);
  for (double v : numbers) {
    const double back = in.f64();
    EXPECT_EQ(std::memcmp(&back, &v, sizeof v), 0);
  }
  EXPECT_EQ(in.text(), std::string("a\0b", 3));
  EXPECT_NO_THROW(in.expect_end());
}

TEST(ByteCodecTest, AReaderRefusesWhatItCannotRead) {
  EXPECT_THROW(ByteReader("\x02").boolean(), CodecError);
  EXPECT_THROW(ByteReader("abc").u32(), CodecError);
  ByteWriter huge;
  huge.u64(std::numeric_limits<std::uint64_t>::max());  // a count no bytes can hold
  EXPECT_THROW(ByteReader(huge.bytes()).count(8), CodecError);
  ByteWriter text;
  text.u32(100);  // a text of 100 bytes with none there
  EXPECT_THROW(ByteReader(text.bytes()).text(), CodecError);
  EXPECT_THROW(ByteReader("x").expect_end(), CodecError);
}

}  // namespace
}  // namespace hoplab
