// Fuzz target: the command-line parser on an argument vector (the input split at NUL bytes),
// without running anything. Checks the parse's own promises: a command or an exit, never both;
// batch mode always has a script and an --out folder.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "hoplab/cli/command_line.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args(1);
  for (std::size_t i = 0; i < size && args.size() <= 64; ++i) {
    if (data[i] == 0)
      args.emplace_back();
    else
      args.back() += static_cast<char>(data[i]);
  }
  if (size == 0) args.clear();
  const hoplab::cli::ParseResult result = hoplab::cli::parse_command_line(args);
  if (result.command) {
    if (result.exit_code != 0 || !result.error.empty()) std::abort();
    if (result.command->batch &&
        (result.command->script.empty() || result.command->out_dir.empty()))
      std::abort();
  } else if (result.exit_code == 0 ? !result.error.empty() : result.error.empty()) {
    std::abort();
  }
  return 0;
}
