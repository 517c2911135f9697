#include "hoplab/lua/context.hpp"

#include <stdexcept>
#include <system_error>

#include "hoplab/core/errors.hpp"

namespace hoplab::lua {
namespace {
constexpr const char* kContextKey = "hoplab.context";
}

std::string RunContext::output_path(const std::string& path, bool make_folders,
                                    const std::string& parameter) const {
  // A Lua string may hold NUL bytes, where the system would cut the name (issue 27: 'n\0b.csv'
  // wrote n).
  if (const auto nul = path.find('\0'); nul != std::string::npos)
    throw InputError(parameter, "a file name without NUL bytes",
                     "\"" + path.substr(0, nul) + "\\0" + path.substr(nul + 1) + "\"");
  std::filesystem::path target(path);
  if (!out_dir.empty()) {
    if (target.is_absolute() && confined)
      throw InputError(parameter, "a relative path (this run may write under its folder only)",
                       "\"" + path + "\"");
    if (target.is_relative()) {
      target = (out_dir / target).lexically_normal();
      if (!under_out_dir(target.string()))
        throw InputError(parameter, "inside --out " + out_dir.string() + " (no .. out of it)",
                         "\"" + path + "\"");
    }
  }
  if (make_folders && writes_files && target.has_parent_path()) {
    std::error_code error;
    std::filesystem::create_directories(target.parent_path(), error);
    if (error) throw std::runtime_error("cannot write " + target.string() + ": " + error.message());
  }
  return target.string();
}

bool RunContext::under_out_dir(const std::string& path) const {
  if (out_dir.empty()) return false;
  const std::filesystem::path relative =
      std::filesystem::path(path).lexically_normal().lexically_relative(out_dir.lexically_normal());
  return !relative.empty() && *relative.begin() != ".." && relative != ".";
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
