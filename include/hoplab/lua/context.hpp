#pragma once
// What a running script needs from the way hoplab was started: where relative output paths
// land (batch mode's --out DIR), the command line for CSV sidecars, and the files written.
#include <filesystem>
#include <lua.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace hoplab::lua {

struct RunContext {
  std::filesystem::path out_dir;  // empty: relative paths are relative to the working directory
  std::string command_line;
  std::vector<std::string> written;                  // every file a trace wrote, in order
  nlohmann::json params = nlohmann::json::object();  // batch mode's --set values, for sidecars

  // An output path: absolute as given, relative ones under out_dir; parent folders created.
  std::string output_path(const std::string& path) const;
};

// The context of the runtime that owns L (set by Runtime).
RunContext& run_context(lua_State* L);
void set_run_context(lua_State* L, RunContext* context);

}  // namespace hoplab::lua
