#pragma once
// Files are written to a temporary name in the target's folder and renamed into place, so no
// half-written file survives an error, a crash or a signal.
//
// A group of files (a CSV and its sidecar) is replaced as a pair: every file is written first;
// then each existing target is kept under a backup name (a hard link, .NAME.old-XXXXXX) and
// the temporaries are renamed over the targets one after the other. If a rename fails, or a
// SIGTERM/SIGHUP/SIGINT arrives before the last one, the targets already replaced get their old
// content back (or are removed when they did not exist), so the pair on disk always matches.
// The renames of a group hold an exclusive flock(2) on the first target's folder, so two writers
// of the same pair (two processes or threads) replace it one whole group after the other.
// Between two renames (microseconds) a concurrent reader can see a new file beside an old one;
// a reader that must not, checks the sidecar's row count against the CSV. On a file system
// without hard links the old content cannot be kept, and a failed second rename leaves the
// first file replaced (the error is still raised). kill -9 can leave .NAME.tmp-XXXXXX and
// .NAME.old-XXXXXX files, never a half-written target.
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace hoplab {

struct FileContent {
  std::string path;
  std::function<void(std::FILE*)> write;  // writes the whole content; may throw
};

// Writes every file to a temporary, then replaces the targets as one group (above); on any
// failure nothing is changed and std::runtime_error names the path and the system's reason.
void write_files_atomically(const std::vector<FileContent>& files);

}  // namespace hoplab
