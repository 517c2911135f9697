#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "hoplab/core/errors.hpp"
#include "hoplab/plan/polyline_terrain.hpp"

namespace hoplab {
namespace {

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream stream(line);
  std::string field;
  while (std::getline(stream, field, ',')) {
    auto begin = field.find_first_not_of(" \t\r");
    auto end = field.find_last_not_of(" \t\r");
    fields.push_back(begin == std::string::npos ? "" : field.substr(begin, end - begin + 1));
  }
  return fields;
}

}  // namespace

PolylineTerrain read_terrain_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw InputError("path", "a readable CSV file", path + " (" + std::strerror(errno) + ")");
  std::string line;
  if (!std::getline(in, line))
    throw InputError("path", "a CSV file with a header x,h", path + " (empty)");
  auto header = split_fields(line);
  int x_column = -1, h_column = -1;
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == "x") x_column = static_cast<int>(i);
    if (header[i] == "h") h_column = static_cast<int>(i);
  }
  if (x_column < 0 || h_column < 0)
    throw InputError("path", "a CSV file whose header names columns x and h",
                     path + " (header: " + line + ")");
  std::vector<TerrainVertex> vertices;
  for (int row = 2; std::getline(in, line); ++row) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    auto fields = split_fields(line);
    auto number = [&](int column, const char* name) {
      const std::string where = path + ":" + std::to_string(row);
      if (column >= static_cast<int>(fields.size()))
        throw InputError(name, "present on every row", "nothing at " + where);
      char* end = nullptr;
      double value = std::strtod(fields[column].c_str(), &end);
      if (fields[column].empty() || *end != '\0')
        throw InputError(name, "a number", "\"" + fields[column] + "\" at " + where);
      return value;
    };
    vertices.push_back({number(x_column, "x"), number(h_column, "h")});
  }
  return PolylineTerrain(std::move(vertices));
}

}  // namespace hoplab
