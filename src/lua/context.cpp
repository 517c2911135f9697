#include "hoplab/lua/context.hpp"

#include <stdexcept>
#include <system_error>

namespace hoplab::lua {
namespace {
constexpr const char* kContextKey = "hoplab.context";
}

std::string RunContext::output_path(const std::string& path) const {
  std::filesystem::path target(path);
  if (target.is_relative() && !out_dir.empty()) target = out_dir / target;
  if (target.has_parent_path()) {
    std::error_code error;
    std::filesystem::create_directories(target.parent_path(), error);
    if (error) throw std::runtime_error("cannot write " + target.string() + ": " + error.message());
  }
  return target.string();
}

RunContext& run_context(lua_State* L) {
  lua_getfield(L, LUA_REGISTRYINDEX, kContextKey);
  auto* context = static_cast<RunContext*>(lua_touserdata(L, -1));
  lua_pop(L, 1);
  if (!context) throw std::logic_error("hoplab: Lua state without a run context");
  return *context;
}

void set_run_context(lua_State* L, RunContext* context) {
  lua_pushlightuserdata(L, context);
  lua_setfield(L, LUA_REGISTRYINDEX, kContextKey);
}

}  // namespace hoplab::lua
