// hop.terrain.from_csv's parser: RFC 4180 quoting as the Trace writer produces it, a duplicate
// column refused, and files that never end (FIFOs, devices) refused before they are read.
#include "hoplab/core/terrain_csv.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>

#include "hoplab/core/csv.hpp"
#include "hoplab/core/errors.hpp"

namespace hoplab {
namespace {

std::string error_of(std::string_view text) {
  try {
    parse_terrain_csv(text, "t.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TerrainCsvParse, ReadsQuotedHeadersAndFields) {
  PolylineTerrain t = parse_terrain_csv(
      "\"note, with comma\",\"x\",\"h\"\r\n\"a \"\"b\"\"\nc\",0,0\r\nz,\"1\",0.1\r\n", "t.csv");
  ASSERT_EQ(t.vertices().size(), 2u);
  EXPECT_EQ(t.vertices()[1].x, 1.0);
  EXPECT_EQ(t.vertices()[1].h, 0.1);
}

TEST(TerrainCsvParse, ReadsBackWhatTheTraceWriterWrote) {
  char pattern[] = "/tmp/hoplab-terrain-csv-XXXXXX";
  const std::filesystem::path dir = mkdtemp(pattern);
  Trace trace({"label,with comma", "x", "h", "say \"hi\"\nthere"});
  trace.push({7, 0.0, 0.0, 1});
  trace.push({7, 2.0, 0.5, 1});
  write_csv(trace, (dir / "p.csv").string(), {});
  PolylineTerrain t = read_terrain_csv((dir / "p.csv").string());
  EXPECT_DOUBLE_EQ(t.height(1.0), 0.25);
  std::filesystem::remove_all(dir);
}

TEST(TerrainCsvParse, DuplicateColumnIsAnError) {
  // Before, the last x column silently won.
  EXPECT_NE(error_of("x,h,x\n0,0,5\n1,0,6\n").find("one column named x"), std::string::npos);
  EXPECT_NE(error_of("x,h,h\n0,0,5\n").find("columns 2 and 3 are both h"), std::string::npos);
}

TEST(TerrainCsvParse, BadRowsNameTheirLine) {
  EXPECT_NE(error_of("x,h\n0,0\n\"1\n\",2\n").find("x must be a number, got \"1\n\" at t.csv:3"),
            std::string::npos);
  EXPECT_NE(error_of("x,h\n0\n").find("h must be present on every row, got nothing at t.csv:2"),
            std::string::npos);
  EXPECT_NE(error_of("x,h\n0,\"unterminated\n").find("t.csv:2 must close every quoted field"),
            std::string::npos);
  EXPECT_NE(error_of("").find("(empty)"), std::string::npos);
}

TEST(TerrainCsvFile, RefusesFilesThatAreNotRegular) {
  // /dev/zero has no line end and never ends: reading it grew memory without bound.
  EXPECT_NE(std::string([] {
              try {
                read_terrain_csv("/dev/zero");
              } catch (const InputError& e) {
                return std::string(e.what());
              }
              return std::string();
            }())
                .find("path must be a regular file"),
            std::string::npos);
  char pattern[] = "/tmp/hoplab-terrain-fifo-XXXXXX";
  const std::filesystem::path dir = mkdtemp(pattern);
  const std::string fifo = (dir / "pipe.csv").string();
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THROW(read_terrain_csv(fifo), InputError);  // opening it would block forever
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hoplab
