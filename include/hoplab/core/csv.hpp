#pragma once
// CSV output of a Trace: a header of column names (quoted per RFC 4180 when a name holds a
// comma, a quote or a line break; core/csv_format.hpp), one row per sample, "%.17g" numbers
// ("nan" and "inf" as such), and a sidecar PATH.json with each column's unit, the trace's
// metadata (model parameters), the hoplab version and the command that made it. The sidecar is
// valid JSON whatever the bytes: invalid UTF-8 becomes U+FFFD.
#include <string>

#include "hoplab/core/trace.hpp"

namespace hoplab {

struct CsvProvenance {
  std::string command;  // the command line that made the file
};

// Writes PATH and PATH.json atomically (core/atomic_file.hpp). Throws std::runtime_error on an
// I/O failure, naming the path.
void write_csv(const Trace& trace, const std::string& path, const CsvProvenance& provenance);

// The sidecar document alone (also used by tests).
nlohmann::json csv_sidecar(const Trace& trace, const CsvProvenance& provenance);

}  // namespace hoplab
