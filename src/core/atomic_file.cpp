#include "hoplab/core/atomic_file.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <utility>

#include "hoplab/core/signal_cleanup.hpp"

namespace hoplab {
namespace {

std::runtime_error file_error(const std::string& path, int error) {
  return std::runtime_error("cannot write " + path + ": " + std::strerror(error));
}

// A written temporary next to its target: removed when this goes out of scope (and at a fatal
// signal) unless it was renamed away.
class Temporary {
 public:
  explicit Temporary(std::string path)
      : path_(std::move(path)), cleanup_(SignalCleanup::remove(path_)) {}
  ~Temporary() {
    if (!path_.empty()) unlink(path_.c_str());
  }
  Temporary(Temporary&& other) noexcept
      : path_(std::exchange(other.path_, {})), cleanup_(std::move(other.cleanup_)) {}
  Temporary& operator=(Temporary&&) = delete;
  Temporary(const Temporary&) = delete;
  const std::string& path() const { return path_; }
  void renamed() {
    cleanup_.release();
    path_.clear();
  }

 private:
  std::string path_;
  SignalCleanup cleanup_;
};

// Creates a temporary next to `path` and writes the content into it.
Temporary write_temporary(const FileContent& file) {
  std::filesystem::path target(file.path);
  std::filesystem::path folder = target.has_parent_path() ? target.parent_path() : ".";
  std::string name = (folder / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
  std::vector<char> pattern(name.begin(), name.end());
  pattern.push_back('\0');
  int fd = mkstemp(pattern.data());
  if (fd < 0) throw file_error(file.path, errno);
  Temporary temporary(pattern.data());
  // mkstemp creates the file 0600; give it the mode a plain fopen would (0666 less umask).
  const mode_t mask = umask(0);
  umask(mask);
  fchmod(fd, 0666 & ~mask);
  std::FILE* stream = fdopen(fd, "w");
  if (!stream) {
    int error = errno;
    close(fd);
    throw file_error(file.path, error);
  }
  try {
    file.write(stream);
  } catch (...) {
    std::fclose(stream);
    throw;
  }
  bool failed = std::ferror(stream) || std::fflush(stream) != 0 || fsync(fileno(stream)) != 0;
  int error = errno;
  if (std::fclose(stream) != 0 && !failed) {
    failed = true;
    error = errno;
  }
  if (failed) throw file_error(file.path, error ? error : EIO);
  return temporary;
}

// How a target is undone if the group cannot be completed.
struct Replacement {
  enum class Old { absent, backed_up, unprotected } old = Old::absent;
  std::string target, backup;
  SignalCleanup cleanup;
};

// Keeps the target's current content under a backup name (a hard link), when it has any.
Replacement prepare(const std::string& target, const std::string& temporary,
                    const std::atomic<bool>& committed) {
  Replacement r;
  r.target = target;
  struct stat info {};
  if (lstat(target.c_str(), &info) != 0) {
    r.cleanup = SignalCleanup::remove_unless(target, committed);
    return r;
  }
  r.old = Replacement::Old::unprotected;
  const std::string stem = temporary.substr(0, temporary.rfind(".tmp-")) + ".old-" +
                           temporary.substr(temporary.rfind(".tmp-") + 5);
  for (int attempt = 0; attempt < 10; ++attempt) {
    std::string backup = stem + (attempt ? "-" + std::to_string(attempt) : "");
    if (link(target.c_str(), backup.c_str()) == 0) {
      r.old = Replacement::Old::backed_up;
      r.backup = backup;
      r.cleanup = SignalCleanup::restore(backup, target, committed);
      break;
    }
    if (errno != EEXIST) break;  // no hard links here (or a folder): the old content is lost
  }
  return r;
}

// Puts back what the targets held before (the failed one's backup is simply removed).
void roll_back(std::vector<Replacement>& done, Replacement& failed) {
  for (Replacement& r : done) {
    if (r.old == Replacement::Old::backed_up)
      std::rename(r.backup.c_str(), r.target.c_str());
    else if (r.old == Replacement::Old::absent)
      unlink(r.target.c_str());
    r.cleanup.release();
  }
  if (failed.old == Replacement::Old::backed_up) unlink(failed.backup.c_str());
  failed.cleanup.release();
}

// An exclusive flock on the targets' folder while a group is renamed into place, so two writers
// of the same files (two processes, or two threads) replace them one group after the other.
class FolderLock {
 public:
  explicit FolderLock(const std::string& target) {
    std::filesystem::path path(target);
    const std::string folder = path.has_parent_path() ? path.parent_path().string() : ".";
    fd_ = open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd_ < 0) throw file_error(target, errno);
    while (flock(fd_, LOCK_EX) != 0) {
      if (errno == EINTR) continue;
      const int error = errno;
      close(fd_);
      throw file_error(target, error);
    }
  }
  ~FolderLock() { close(fd_); }  // closing releases the lock
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace

void write_files_atomically(const std::vector<FileContent>& files) {
  std::vector<Temporary> temporaries;
  for (const auto& file : files) temporaries.push_back(write_temporary(file));
  if (files.empty()) return;
  FolderLock lock(files.front().path);
  std::atomic<bool> committed{false};
  std::vector<Replacement> done;
  for (std::size_t i = 0; i < files.size(); ++i) {
    Replacement r = prepare(files[i].path, temporaries[i].path(), committed);
    if (std::rename(temporaries[i].path().c_str(), files[i].path.c_str()) != 0) {
      int error = errno;
      roll_back(done, r);
      throw file_error(files[i].path, error);
    }
    temporaries[i].renamed();
    done.push_back(std::move(r));
  }
  committed = true;
  for (Replacement& r : done) {
    if (r.old == Replacement::Old::backed_up) unlink(r.backup.c_str());
    r.cleanup.release();
  }
}

}  // namespace hoplab
