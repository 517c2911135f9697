#pragma once
// Asking for a large block before a long computation needs it: under a memory limit
// (ulimit -v, a batch system's) a study that would fail only after hours of cells fails at once,
// with "out of memory" and the size.
#include <string>

namespace hoplab {

// Throws std::runtime_error("out of memory: WHAT needs N GiB") when `bytes` cannot be
// allocated now (the block is taken and given back untouched, so it costs no memory).
void require_memory(double bytes, const std::string& what);

// "1.5 GiB", "300 MiB"
std::string memory_size_text(double bytes);

}  // namespace hoplab
