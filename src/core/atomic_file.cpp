#include "hoplab/core/atomic_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace hoplab {
namespace {

std::runtime_error file_error(const std::string& path, int error) {
  return std::runtime_error("cannot write " + path + ": " + std::strerror(error));
}

// Writes one temporary next to `path`; returns its name.
std::string write_temporary(const FileContent& file) {
  std::filesystem::path target(file.path);
  std::filesystem::path folder = target.has_parent_path() ? target.parent_path() : ".";
  std::string name = (folder / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
  std::vector<char> pattern(name.begin(), name.end());
  pattern.push_back('\0');
  int fd = mkstemp(pattern.data());
  if (fd < 0) throw file_error(file.path, errno);
  std::string temporary(pattern.data());
  // mkstemp creates the file 0600; give it the mode a plain fopen would (0666 less umask).
  const mode_t mask = umask(0);
  umask(mask);
  fchmod(fd, 0666 & ~mask);
  std::FILE* stream = fdopen(fd, "w");
  if (!stream) {
    int error = errno;
    close(fd);
    unlink(temporary.c_str());
    throw file_error(file.path, error);
  }
  try {
    file.write(stream);
  } catch (...) {
    std::fclose(stream);
    unlink(temporary.c_str());
    throw;
  }
  bool failed = std::ferror(stream) || std::fflush(stream) != 0 || fsync(fileno(stream)) != 0;
  int error = errno;
  if (std::fclose(stream) != 0 && !failed) {
    failed = true;
    error = errno;
  }
  if (failed) {
    unlink(temporary.c_str());
    throw file_error(file.path, error ? error : EIO);
  }
  return temporary;
}

}  // namespace

void write_files_atomically(const std::vector<FileContent>& files) {
  std::vector<std::string> temporaries;
  try {
    for (const auto& file : files) temporaries.push_back(write_temporary(file));
  } catch (...) {
    for (const auto& temporary : temporaries) unlink(temporary.c_str());
    throw;
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (std::rename(temporaries[i].c_str(), files[i].path.c_str()) != 0) {
      int error = errno;
      for (std::size_t j = i; j < files.size(); ++j) unlink(temporaries[j].c_str());
      throw file_error(files[i].path, error);
    }
  }
}

}  // namespace hoplab
