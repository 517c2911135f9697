#include "hoplab/engine/checkpoint.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "cell_codec.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/engine/study_identity.hpp"

namespace hoplab {
namespace {

constexpr std::string_view kMagic = "HOPLAB-CHECKPOINT\n";
constexpr std::uint32_t kFormat = 1;
constexpr std::size_t kRecordHead = 8;  // u32 length, u32 CRC-32

std::string quoted(const std::string& path) {
  return "\"" + path + "\"";
}

[[noreturn]] void refuse(const std::string& rule, const std::string& path, const std::string& why) {
  // Free-form: the reason (which names the first difference) is never cut short.
  throw InputError("checkpoint must be " + rule + ", got " + quoted(path) + " (" + why + ")");
}

std::string header_bytes(const std::string& identity) {
  ByteWriter out;
  out.raw(kMagic);
  out.u32(kFormat);
  out.u32(static_cast<std::uint32_t>(identity.size()));
  out.u32(crc32(identity));
  out.raw(identity);
  return out.take();
}

// "/alpha/2: 0.2 in the file, 0.25 here": the first place where two identities differ.
std::string first_difference(const nlohmann::json& stored, const nlohmann::json& current) {
  const nlohmann::json patch = nlohmann::json::diff(stored, current);
  if (patch.empty()) return "no difference";
  const std::string where = patch[0].value("path", std::string("/"));
  const nlohmann::json::json_pointer pointer(where);
  auto shown = [&](const nlohmann::json& document) {
    return document.contains(pointer) ? document.at(pointer).dump() : std::string("nothing");
  };
  return (where.empty() ? "/" : where) + ": " + shown(stored) + " in the file, " + shown(current) +
         " here";
}

std::string read_whole(int fd, const std::string& path) {
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t got = ::read(fd, buffer, sizeof buffer);
    if (got == 0) return text;
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) throw std::runtime_error("checkpoint " + path + ": " + std::strerror(errno));
    text.append(buffer, static_cast<std::size_t>(got));
  }
}

}  // namespace

Checkpoint::Checkpoint(const std::string& path, const nlohmann::json& identity, std::size_t cells,
                       bool trust)
    : path_(path), last_sync_(std::chrono::steady_clock::now()) {
  if (path.empty()) throw InputError("checkpoint", "a file name", "\"\"");
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0)
    refuse("a file in an existing folder this process can write", path, std::strerror(errno));
  try {
    struct stat info;
    if (::fstat(fd_, &info) != 0 || !S_ISREG(info.st_mode))
      refuse("a regular file", path, "not a regular file");
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0)
      refuse("a file no other process is using", path, "another hoplab process has it open");
    const std::string text = read_whole(fd_, path);
    const std::string header = header_bytes(identity.dump());
    if (text.size() < header.size() && header.compare(0, text.size(), text) == 0) {
      // New, or a header that a crash cut short: start the journal.
      if (::ftruncate(fd_, 0) != 0) throw std::runtime_error(std::strerror(errno));
      write_all(header);
      sync();
    } else {
      read_existing(text, identity, cells, trust);
    }
  } catch (...) {
    ::close(fd_);
    throw;
  }
}

Checkpoint::~Checkpoint() {
  try {
    sync();
  } catch (...) {  // a destructor cannot report; the last records are still in the page cache
  }
  ::close(fd_);
}

// The identity in the header of `text`, checked against `identity`; returns where the records
// begin.
std::size_t Checkpoint::read_header(const std::string& text, const nlohmann::json& identity) {
  const std::string rule = "a checkpoint of this study (or a new file)";
  if (text.compare(0, kMagic.size(), kMagic) != 0) refuse(rule, path_, "not a hoplab checkpoint");
  ByteReader head(std::string_view(text).substr(kMagic.size()));
  std::string stored_text;
  try {
    const std::uint32_t format = head.u32();
    if (format != kFormat)
      refuse(rule, path_,
             "checkpoint format " + std::to_string(format) + ", this hoplab reads " +
                 std::to_string(kFormat));
    const std::uint32_t length = head.u32(), crc = head.u32();
    if (length > head.remaining()) throw CodecError("short header");
    stored_text = text.substr(text.size() - head.remaining(), length);
    if (crc32(stored_text) != crc) throw CodecError("header checksum");
  } catch (const CodecError&) {
    refuse(rule, path_, "a damaged header; delete the file to start the study again");
  }
  const nlohmann::json stored = nlohmann::json::parse(stored_text, nullptr, false);
  if (stored.is_discarded())
    refuse(rule, path_,
           "a header that does not parse as JSON, so it names no study; delete the file to start "
           "again");
  // Compared as text: JSON's == holds nothing equal to a NaN, and text is what the file keeps.
  if (stored.dump() != identity.dump())
    refuse(rule, path_,
           "written for another study, " + first_difference(stored, identity) +
               "; give another path, or delete it to start again");
  return kMagic.size() + 12 + stored_text.size();
}

void Checkpoint::read_existing(const std::string& text, const nlohmann::json& identity,
                               std::size_t cells, bool trust) {
  std::size_t position = read_header(text, identity);
  const std::vector<std::string> unchecked = unverified_parts(identity);
  if (position < text.size() && !unchecked.empty()) {
    if (!trust) {
      std::string parts;
      for (const std::string& part : unchecked) parts += (parts.empty() ? "" : "; ") + part;
      refuse("a checkpoint of this study (or a new file)", path_,
             "its cells depend on what hoplab cannot compare: " + parts +
                 "; resume = \"trust\" resumes it all the same, or delete it to start again");
    }
    trusted_ = unchecked;
  }
  while (position < text.size()) {
    if (text.size() - position < kRecordHead) break;
    ByteReader record_head(std::string_view(text).substr(position, kRecordHead));
    const std::uint32_t length = record_head.u32(), crc = record_head.u32();
    if (length > text.size() - position - kRecordHead) break;  // cut short by a crash
    const std::string_view payload = std::string_view(text).substr(position + kRecordHead, length);
    if (crc32(payload) != crc) break;
    try {
      ByteReader in(payload);
      const std::uint64_t cell = in.u64();
      CellResult result = cell_codec::read_cell(in);
      if (cell >= cells || !in.at_end() || result.status == CellStatus::pending) break;
      records_.emplace_back(static_cast<std::size_t>(cell), std::move(result));
    } catch (const CodecError&) {
      break;
    }
    position += kRecordHead + length;
  }
  dropped_ = text.size() - position;
  if (dropped_ > 0) {
    if (::ftruncate(fd_, static_cast<off_t>(position)) != 0)
      throw std::runtime_error("checkpoint " + path_ + ": " + std::strerror(errno));
    dirty_ = true;
    sync();
  }
}

void Checkpoint::write_all(const std::string& bytes) {
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw std::runtime_error("checkpoint " + path_ + ": " + std::strerror(errno));
    written += static_cast<std::size_t>(n);
  }
  dirty_ = true;
}

std::string Checkpoint::record(std::size_t cell, const CellResult& result) {
  ByteWriter payload;
  payload.u64(cell);
  cell_codec::write_cell(payload, result);
  ByteWriter record;
  record.u32(static_cast<std::uint32_t>(payload.bytes().size()));
  record.u32(crc32(payload.bytes()));
  record.raw(payload.bytes());
  return record.take();
}

void Checkpoint::append(const std::string& record) {
  bool due = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    write_all(record);
    const auto now = std::chrono::steady_clock::now();
    if (now - last_sync_ >= std::chrono::seconds(1)) {
      due = true;
      dirty_ = false;
      last_sync_ = now;
    }
  }
  if (due) fsync_now();
}

void Checkpoint::sync() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!dirty_) return;
    dirty_ = false;
    last_sync_ = std::chrono::steady_clock::now();
  }
  fsync_now();
}

void Checkpoint::fsync_now() const {
  if (::fsync(fd_) != 0)
    throw std::runtime_error("checkpoint " + path_ + ": " + std::strerror(errno));
}

}  // namespace hoplab
