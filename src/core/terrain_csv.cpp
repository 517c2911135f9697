#include "hoplab/core/terrain_csv.hpp"

#include <sys/stat.h>

#include <boost/crc.hpp>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "hoplab/core/csv_format.hpp"
#include "hoplab/core/errors.hpp"

namespace hoplab {
namespace {

// The column named `name` in the header; InputError when it is missing or there twice.
std::size_t header_column(const std::vector<std::string>& header, const char* name,
                          const std::string& source) {
  std::size_t found = header.size();
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] != name) continue;
    if (found != header.size())
      throw InputError("path", std::string("a CSV file with one column named ") + name,
                       source + " (columns " + std::to_string(found + 1) + " and " +
                           std::to_string(i + 1) + " are both " + name + ")");
    found = i;
  }
  if (found == header.size())
    throw InputError("path", "a CSV file whose header names columns x and h",
                     source + " (no column " + name + ")");
  return found;
}

double field_number(const std::vector<std::string>& fields, std::size_t column, const char* name,
                    const std::string& where) {
  if (column >= fields.size())
    throw InputError(name, "present on every row", "nothing at " + where);
  const std::string& text = fields[column];
  char* end = nullptr;
  double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size())
    throw InputError(name, "a number", "\"" + text + "\" at " + where);
  return value;
}

bool blank_record(const std::vector<std::string>& fields) {
  return fields.size() == 1 && fields[0].empty();
}

// The whole file, refused when it is not a regular file (a FIFO or /dev/zero would never end)
// or larger than kMaxTerrainCsvBytes.
std::string read_file(const std::string& path) {
  // stat first: opening a FIFO would block until a writer comes.
  struct stat info {};
  if (stat(path.c_str(), &info) != 0)
    throw InputError("path", "a readable CSV file", path + " (" + std::strerror(errno) + ")");
  if (!S_ISREG(info.st_mode))
    throw InputError("path", "a regular file", path + " (not a regular file)");
  if (static_cast<std::size_t>(info.st_size) > kMaxTerrainCsvBytes)
    throw InputError("path", "a CSV file of at most 256 MiB",
                     path + " (" + std::to_string(info.st_size) + " bytes)");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError("path", "a readable CSV file", path + " (" + std::strerror(errno) + ")");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

PolylineTerrain parse_terrain_csv(std::string_view text, const std::string& source) {
  CsvReader reader(text, source);
  std::vector<std::string> fields;
  if (!reader.next(fields))
    throw InputError("path", "a CSV file with a header x,h", source + " (empty)");
  const std::size_t x_column = header_column(fields, "x", source);
  const std::size_t h_column = header_column(fields, "h", source);
  std::vector<TerrainVertex> vertices;
  while (reader.next(fields)) {
    if (blank_record(fields)) continue;
    const std::string where = source + ":" + std::to_string(reader.line());
    vertices.push_back(
        {field_number(fields, x_column, "x", where), field_number(fields, h_column, "h", where)});
  }
  return PolylineTerrain(std::move(vertices));
}

PolylineTerrain read_terrain_csv(const std::string& path) {
  const std::string text = read_file(path);
  boost::crc_32_type crc;
  crc.process_bytes(text.data(), text.size());
  char hex[9];
  std::snprintf(hex, sizeof hex, "%08x", static_cast<unsigned>(crc.checksum()));
  return parse_terrain_csv(text, path)
      .made_by({{"kind", "csv"}, {"file", path}, {"bytes", text.size()}, {"crc32", hex}});
}

}  // namespace hoplab
