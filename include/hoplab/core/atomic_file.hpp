#pragma once
// Files are written to a temporary name in the target's folder and renamed into place, so no
// half-written file survives an error, a crash or a kill.
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace hoplab {

struct FileContent {
  std::string path;
  std::function<void(std::FILE*)> write;  // writes the whole content; may throw
};

// Writes every file to a temporary, then renames them all; on any failure the temporaries are
// removed and std::runtime_error names the path and the system's reason.
void write_files_atomically(const std::vector<FileContent>& files);

}  // namespace hoplab
