#pragma once
// The checkpoint of a study: an append-only journal of its finished cells, so a study killed by
// kill -9, a node failure or a time limit resumes where it stopped. The file:
//
//   header   "HOPLAB-CHECKPOINT\n", u32 format version (1), u32 identity length n,
//            u32 CRC-32 of the identity, n bytes of identity (JSON text)
//   records  u32 payload length m, u32 CRC-32 of the payload, m bytes of payload
//            (u64 cell index, then the cell's result; src/engine/cell_codec.hpp)
//
// Checksums are CRC-32 (IEEE 802.3, as zlib; Boost.CRC's crc_32_type, engine/byte_codec.hpp).
//
// integers little-endian. Each record is written with one write() as its cell finishes, and the
// file is fsynced at most once a second and when the journal closes, so a killed process loses
// nothing it finished and a machine that goes down loses at most the last second. A record that
// runs past the end of the file (the write a crash cut short) or fails its checksum is dropped
// with everything after it, and the file is cut back to the last good record before anything
// is appended. The identity (what the results depend on) is compared whole when a journal is
// reopened: a journal of another study, or one whose identity does not parse, is refused, naming
// the first difference. An identity with parts hoplab cannot compare (study_identity.hpp's
// unverified marks: a C function it does not know, a userdata that is no hoplab object) resumes
// its records only when the caller trusts the journal (resume = "trust"); they are refused
// otherwise, naming those parts.
#include <chrono>
#include <cstddef>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "hoplab/engine/cell_engine.hpp"

namespace hoplab {

class Checkpoint {
 public:
  // Opens `path` (made when missing) for the study `identity` of `cells` cells, and reads the
  // records it holds. InputError (parameter "checkpoint") when its folder is missing or cannot
  // be written, the path is a folder, another process has it open, the file is not a hoplab
  // checkpoint, it was written for another identity, or it holds records of an identity with
  // unverified parts and `trust` is false.
  Checkpoint(const std::string& path, const nlohmann::json& identity, std::size_t cells,
             bool trust = false);
  ~Checkpoint();
  Checkpoint(const Checkpoint&) = delete;
  Checkpoint& operator=(const Checkpoint&) = delete;

  // The cells read when the journal was opened, in file order (a cell's last record wins).
  std::vector<std::pair<std::size_t, CellResult>> take_records() { return std::move(records_); }
  // Bytes dropped from the end when it was opened (a partial or corrupt tail), 0 if none.
  std::size_t dropped_bytes() const { return dropped_; }

  // The unverified parts of the identity when records were resumed on trust ("/pointer: why").
  const std::vector<std::string>& trusted() const { return trusted_; }

  // The record of `cell`'s result (head and payload), to append.
  static std::string record(std::size_t cell, const CellResult& result);
  // Appends a record (one write), and fsyncs when a second has passed since the last fsync;
  // std::runtime_error when either fails. Safe from any thread: records never interleave, and
  // the fsync holds no lock.
  void append(const std::string& record);
  // fsync now if anything was written since the last one.
  void sync();

 private:
  void read_existing(const std::string& text, const nlohmann::json& identity, std::size_t cells,
                     bool trust);
  std::size_t read_header(const std::string& text, const nlohmann::json& identity);
  void write_all(const std::string& bytes);
  void fsync_now() const;

  std::string path_;
  int fd_ = -1;
  std::mutex mutex_;  // the writes and the sync bookkeeping
  bool dirty_ = false;
  std::chrono::steady_clock::time_point last_sync_;
  std::vector<std::pair<std::size_t, CellResult>> records_;
  std::size_t dropped_ = 0;
  std::vector<std::string> trusted_;
};

}  // namespace hoplab
