#pragma once
// CSV fields and records as RFC 4180 has them: a field holding a comma, a double quote, a
// carriage return or a line feed is written between double quotes, with each quote doubled
// ("a,b" -> "\"a,b\""); every other field is written as is. Reading undoes it: a quoted field
// may span lines. Used by the Trace writer (core/csv.hpp) and the terrain reader
// (hop.terrain.from_csv), so what one writes the other reads back.
#include <cstddef>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

namespace hoplab {

// The field as written in a CSV record (quoted when needed).
std::string csv_field(const std::string& text);
// Writes a number as a CSV field: %.17g (read back exactly), nan, inf or -inf.
void write_csv_number(std::FILE* out, double value);

// Reads records from CSV text. Records end at LF or CRLF. Unquoted fields are trimmed of
// spaces and tabs; a quoted field keeps every byte between its quotes (leading and trailing
// spaces around the quotes are dropped). Throws InputError(source, ...) for an unterminated
// quote or text after a closing quote.
class CsvReader {
 public:
  // `source` names the text in errors (a path); `text` must outlive the reader.
  CsvReader(std::string_view text, std::string source);

  // The next record's fields; false at the end of the text. A blank line is a record with one
  // empty field.
  bool next(std::vector<std::string>& fields);
  // The line (1-based) on which the last record returned by next() began.
  int line() const { return record_line_; }

 private:
  std::string quoted_field();
  std::string plain_field();

  std::string_view text_;
  std::string source_;
  std::size_t at_ = 0;
  int line_ = 1, record_line_ = 0;
};

}  // namespace hoplab
