#include "hoplab/core/csv.hpp"

#include <cmath>
#include <cstdio>

#include "hoplab/core/atomic_file.hpp"
#include "hoplab/core/csv_format.hpp"
#include "hoplab/core/interrupt.hpp"
#include "hoplab/core/version.hpp"

namespace hoplab {
namespace {

void write_table(const Trace& trace, std::FILE* out) {
  const auto& names = trace.names();
  for (std::size_t c = 0; c < names.size(); ++c) {
    if (c) std::fputc(',', out);
    const std::string field = csv_field(names[c]);
    std::fwrite(field.data(), 1, field.size(), out);
  }
  std::fputc('\n', out);
  for (std::size_t r = 0; r < trace.row_count(); ++r) {
    if (r % 4096 == 0) poll_interrupt();
    for (std::size_t c = 0; c < names.size(); ++c) {
      if (c) std::fputc(',', out);
      write_csv_number(out, trace.column(c)[r]);
    }
    std::fputc('\n', out);
  }
}

}  // namespace

nlohmann::json csv_sidecar(const Trace& trace, const CsvProvenance& provenance) {
  nlohmann::json columns = nlohmann::json::array();
  for (std::size_t c = 0; c < trace.column_count(); ++c)
    columns.push_back({{"name", trace.names()[c]}, {"unit", trace.units()[c]}});
  // What made the data (trace metadata: "model", "call", the user's "parameters", ...) sits
  // beside what the file is.
  nlohmann::json sidecar =
      trace.metadata().is_object() ? trace.metadata() : nlohmann::json::object();
  sidecar["hoplab_version"] = kVersion;
  sidecar["command"] = provenance.command;
  sidecar["rows"] = trace.row_count();
  sidecar["columns"] = columns;
  return sidecar;
}

void write_csv(const Trace& trace, const std::string& path, const CsvProvenance& provenance) {
  // Text that is not UTF-8 (a Latin-1 file name in the command, a column name with a stray
  // byte) is written with U+FFFD in place of each invalid sequence, so the sidecar is always
  // valid JSON.
  const std::string sidecar =
      csv_sidecar(trace, provenance).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) +
      "\n";
  write_files_atomically({
      {path, [&](std::FILE* out) { write_table(trace, out); }},
      {path + ".json",
       [&](std::FILE* out) { std::fwrite(sidecar.data(), 1, sidecar.size(), out); }},
  });
}

}  // namespace hoplab
