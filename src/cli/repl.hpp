#pragma once
// The interactive loop: prompt "hop> ", continuation ".. " for incomplete chunks (lua.c's
// <eof> rule), bare expressions printed readably, errors reported without leaving. With line
// editing (libedit, BSD-licensed): history in ~/.hoplab_history and tab completion.
#include <string>

#include "hoplab/lua/runtime.hpp"

namespace hoplab::lua {

struct ReplOptions {
  bool line_editing = true;  // false: plain prompts on stdout, lines from stdin (hoplab -i)
  std::string history_path;  // empty: no history file
};

void run_repl(Runtime& runtime, const ReplOptions& options);

}  // namespace hoplab::lua
