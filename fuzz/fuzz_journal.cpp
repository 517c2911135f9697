// Fuzz target: the checkpoint journal reader (engine/checkpoint.hpp) on arbitrary files. The
// input is the journal's bytes; when its last byte is odd the checksums of its header and of
// each record are first set right, so the fuzzer reaches the header's JSON and the records'
// payloads (a journal written by hand, or by another tool, passes its checksums too). Checked:
// - a journal is opened for the study its header names: it is refused, or resumes records of
//   that study's cells only, and the file as it is left (cut back to its last good record)
//   opens again with the same records and nothing to drop;
// - a journal whose header text does not parse as JSON is refused, whatever study opens it;
// - a journal of another study is refused (or, when the file holds nothing of a journal, is
//   started anew without records).
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "hoplab/core/errors.hpp"
#include "hoplab/engine/byte_codec.hpp"
#include "hoplab/engine/checkpoint.hpp"

namespace {

using hoplab::Checkpoint;
constexpr std::string_view kMagic = "HOPLAB-CHECKPOINT\n";
constexpr std::size_t kHead = kMagic.size() + 12;  // magic, format, length, CRC-32

std::string journal_path;

void check(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "fuzz_journal: %s\n", what);
  std::abort();
}

void put_u32(std::string& bytes, std::size_t at, std::uint32_t value) {
  for (int i = 0; i < 4; ++i) bytes[at + i] = static_cast<char>((value >> (8 * i)) & 0xff);
}

std::uint32_t get_u32(const std::string& bytes, std::size_t at) {
  hoplab::ByteReader in(std::string_view(bytes).substr(at, 4));
  return in.u32();
}

// The header's identity text, if the header is whole.
bool header_text(const std::string& bytes, std::string& text) {
  if (bytes.size() < kHead || bytes.compare(0, kMagic.size(), kMagic) != 0) return false;
  const std::uint32_t length = get_u32(bytes, kMagic.size() + 4);
  if (length > bytes.size() - kHead) return false;
  text = bytes.substr(kHead, length);
  return true;
}

// Sets the header's and every whole record's CRC-32 right.
void fix_checksums(std::string& bytes) {
  std::string text;
  if (!header_text(bytes, text)) return;
  put_u32(bytes, kMagic.size() + 8, hoplab::crc32(text));
  for (std::size_t at = kHead + text.size(); bytes.size() - at >= 8;) {
    const std::uint32_t length = get_u32(bytes, at);
    if (length > bytes.size() - at - 8) break;
    put_u32(bytes, at + 4, hoplab::crc32(std::string_view(bytes).substr(at + 8, length)));
    at += 8 + length;
  }
}

void write_file(const std::string& bytes) {
  std::ofstream(journal_path, std::ios::binary | std::ios::trunc) << bytes;
}

// Opens the journal for `identity`; false when it is refused.
bool open_journal(const nlohmann::json& identity, std::size_t cells, bool trust,
                  std::size_t& records, std::size_t& dropped) {
  try {
    Checkpoint journal(journal_path, identity, cells, trust);
    const auto taken = journal.take_records();
    for (const auto& [cell, result] : taken) {
      check(cell < cells, "a record of a cell the study does not have");
      check(result.status != hoplab::CellStatus::pending, "a pending record");
    }
    records = taken.size();
    dropped = journal.dropped_bytes();
    return true;
  } catch (const hoplab::InputError&) {
    return false;
  }
}

std::size_t cells_of(const nlohmann::json& identity) {
  if (identity.is_object() && identity.contains("cells") && identity["cells"].is_number_unsigned())
    return std::min<std::size_t>(identity["cells"].get<std::size_t>(), 1u << 16);
  return 64;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  journal_path = "/tmp/hoplab-fuzz-journal-" + std::to_string(::getpid()) + ".ckpt";
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  if (!bytes.empty() && (bytes.back() & 1)) fix_checksums(bytes);
  std::string text;
  const bool whole = header_text(bytes, text);
  const nlohmann::json named = nlohmann::json::parse(text, nullptr, false);
  const bool parses = whole && !named.is_discarded();
  std::size_t records = 0, dropped = 0;

  const nlohmann::json other = {{"fuzz", "another study"}};
  write_file(bytes);
  const bool opened = open_journal(other, 64, true, records, dropped);
  if (whole && !parses)
    check(!opened, "a header that does not parse was accepted");
  else if (opened && !(parses && named.dump() == other.dump()))
    check(records == 0, "a journal of another study resumed records");
  if (parses) {
    write_file(bytes);
    const std::size_t cells = cells_of(named);
    const bool trust = size % 2 == 0;
    if (open_journal(named, cells, trust, records, dropped)) {
      std::size_t again = 0, dropped_again = 0;
      check(open_journal(named, cells, trust, again, dropped_again), "a journal left unreadable");
      check(again == records && dropped_again == 0, "a journal left with another tail");
    }
  }
  std::remove(journal_path.c_str());
  return 0;
}
