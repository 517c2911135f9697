#include "hoplab/core/csv_format.hpp"

#include <cmath>

#include "hoplab/core/errors.hpp"

namespace hoplab {

void write_csv_number(std::FILE* out, double value) {
  if (std::isnan(value))
    std::fputs("nan", out);
  else if (std::isinf(value))
    std::fputs(value > 0 ? "inf" : "-inf", out);
  else
    std::fprintf(out, "%.17g", value);
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

CsvReader::CsvReader(std::string_view text, std::string source)
    : text_(text), source_(std::move(source)) {}

namespace {
bool blank(char c) {
  return c == ' ' || c == '\t';
}
}  // namespace

std::string CsvReader::quoted_field() {
  const int opened = line_;
  std::string field;
  for (++at_; at_ < text_.size(); ++at_) {
    char c = text_[at_];
    if (c == '"') {
      if (at_ + 1 < text_.size() && text_[at_ + 1] == '"') {
        field += '"';
        ++at_;
        continue;
      }
      ++at_;
      while (at_ < text_.size() && blank(text_[at_])) ++at_;
      if (at_ < text_.size() && text_[at_] != ',' && text_[at_] != '\n' && text_[at_] != '\r')
        throw InputError(source_ + ":" + std::to_string(line_) +
                         " must have a comma or a line end after a closing quote (RFC 4180), "
                         "got text after it");
      return field;
    }
    if (c == '\n') ++line_;
    field += c;
  }
  throw InputError(source_ + ":" + std::to_string(opened) +
                   " must close every quoted field (RFC 4180), got a quote opened here that "
                   "never closes");
}

std::string CsvReader::plain_field() {
  const std::size_t begin = at_;
  while (at_ < text_.size() && text_[at_] != ',' && text_[at_] != '\n' && text_[at_] != '\r') ++at_;
  std::size_t end = at_;
  while (end > begin && blank(text_[end - 1])) --end;
  return std::string(text_.substr(begin, end - begin));
}

bool CsvReader::next(std::vector<std::string>& fields) {
  fields.clear();
  if (at_ >= text_.size()) return false;
  record_line_ = line_;
  while (true) {
    while (at_ < text_.size() && blank(text_[at_])) ++at_;
    fields.push_back(at_ < text_.size() && text_[at_] == '"' ? quoted_field() : plain_field());
    if (at_ < text_.size() && text_[at_] == ',') {
      ++at_;
      continue;
    }
    // A record ends at LF, CRLF, a lone CR, or the end of the text.
    if (at_ < text_.size() && text_[at_] == '\r') ++at_;
    if (at_ < text_.size() && text_[at_] == '\n') ++at_;
    ++line_;
    return true;
  }
}

}  // namespace hoplab
