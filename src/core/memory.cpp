#include "hoplab/core/memory.hpp"

#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace hoplab {

std::string memory_size_text(double bytes) {
  char text[64];
  if (bytes >= 1024.0 * 1024 * 1024)
    std::snprintf(text, sizeof text, "%.3g GiB", bytes / (1024.0 * 1024 * 1024));
  else
    std::snprintf(text, sizeof text, "%.3g MiB", bytes / (1024.0 * 1024));
  return text;
}

void require_memory(double bytes, const std::string& what) {
  const bool representable =
      bytes >= 0 && bytes < static_cast<double>(std::numeric_limits<std::size_t>::max() / 2);
  void* block = representable ? std::malloc(static_cast<std::size_t>(bytes)) : nullptr;
  if (!block)
    throw std::runtime_error("out of memory: " + what + " needs " + memory_size_text(bytes));
  std::free(block);
}

}  // namespace hoplab
