#pragma once
// The embedded Lua interpreter with the hop module: runs files, chunks and stdin the way lua.c
// does (arg table, tracebacks), and reports how a run ended.
#include <lua.hpp>
#include <map>
#include <string>
#include <vector>

#include "hoplab/lua/context.hpp"

namespace hoplab::lua {

enum class RunStatus { ok, error, interrupted, cannot_open };

class Runtime {
 public:
  explicit Runtime(RunContext context);
  ~Runtime();
  Runtime(const Runtime&) = delete;
  Runtime& operator=(const Runtime&) = delete;

  lua_State* state() { return L_; }
  RunContext& context() { return context_; }

  // `params` (batch mode's --set): values that read as Lua numbers become numbers.
  void set_params(const std::map<std::string, std::string>& params);
  // The `arg` table as lua.c sets it: arg[0] = script, arg[1..] = args, arg[-1] = program.
  void set_args(const std::string& program, const std::string& script,
                const std::vector<std::string>& args);

  // Each prints "hoplab: FILE:LINE: message" and a traceback on stderr when the run fails.
  // `path` "-" reads the script from standard input.
  RunStatus run_file(const std::string& path, const std::vector<std::string>& args);
  RunStatus run_chunk(const std::string& chunk, const std::string& chunk_name);

  // Runs the function on top of the stack (with `nargs` arguments above it) under a traceback
  // handler and the Ctrl-C hook; leaves `nresults` results or the error message.
  int call(int nargs, int nresults);
  // How a call that returned `lua_status` ended; an error's message (on top of the stack,
  // popped) is printed on stderr after `prefix`. Only an interrupt error that nobody caught
  // is RunStatus::interrupted.
  RunStatus report(int lua_status, const char* prefix);

 private:
  lua_State* L_;
  RunContext context_;
};

}  // namespace hoplab::lua
