#include "pretty.hpp"

#include <algorithm>
#include <cctype>
#include <vector>

#include "hoplab/lua/step_events.hpp"

namespace hoplab::lua {
namespace {

constexpr int kMaxDepth = 4;
constexpr std::size_t kMaxItems = 40;

bool is_identifier(const std::string& text) {
  if (text.empty() || std::isdigit(static_cast<unsigned char>(text[0]))) return false;
  return std::all_of(text.begin(), text.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

class Printer {
 public:
  explicit Printer(lua_State* L) : L_(L) {}

  std::string value(int index, int depth, bool nested) {
    index = lua_absindex(L_, index);
    switch (lua_type(L_, index)) {
      case LUA_TSTRING:
        return nested ? quoted(lua_tostring(L_, index)) : lua_tostring(L_, index);
      case LUA_TTABLE:
        if (!luaL_getmetafield(L_, index, "__tostring")) return table(index, depth);
        lua_pop(L_, 1);
        [[fallthrough]];
      default: {
        std::string text = luaL_tolstring(L_, index, nullptr);
        lua_pop(L_, 1);
        return text;
      }
    }
  }

 private:
  std::string table(int index, int depth) {
    const void* identity = lua_topointer(L_, index);
    if (std::find(open_.begin(), open_.end(), identity) != open_.end()) return "<cycle>";
    if (depth >= kMaxDepth) return "{...}";
    open_.push_back(identity);
    std::vector<std::string> items;
    lua_Integer length = static_cast<lua_Integer>(lua_rawlen(L_, index));
    for (lua_Integer i = 1; i <= length && items.size() < kMaxItems; ++i) {
      lua_rawgeti(L_, index, i);
      items.push_back(value(-1, depth + 1, true));
      lua_pop(L_, 1);
    }
    std::vector<std::pair<std::string, std::string>> fields;
    complete_step_events(L_, index);
    std::size_t extra = length > static_cast<lua_Integer>(kMaxItems) ? length - kMaxItems : 0;
    lua_pushnil(L_);
    while (lua_next(L_, index)) {
      bool in_sequence =
          lua_isinteger(L_, -2) && lua_tointeger(L_, -2) >= 1 && lua_tointeger(L_, -2) <= length;
      if (!in_sequence) {
        std::string key;
        if (lua_type(L_, -2) == LUA_TSTRING && is_identifier(lua_tostring(L_, -2)))
          key = lua_tostring(L_, -2);
        else
          key = "[" + value(-2, kMaxDepth, true) + "]";
        fields.emplace_back(key, value(-1, depth + 1, true));
      }
      lua_pop(L_, 1);
    }
    open_.pop_back();
    std::sort(fields.begin(), fields.end());
    for (const auto& [key, text] : fields) {
      if (items.size() >= kMaxItems) {
        ++extra;
        continue;
      }
      items.push_back(key + " = " + text);
    }
    if (extra) items.push_back("... (" + std::to_string(extra) + " more)");
    if (items.empty()) return "{}";
    std::string flat = "{";
    for (std::size_t i = 0; i < items.size(); ++i) flat += (i ? ", " : "") + items[i];
    flat += "}";
    if (flat.size() <= 78 && flat.find('\n') == std::string::npos) return flat;
    std::string indent(2 * (depth + 1), ' ');
    std::string broken = "{\n";
    for (const auto& item : items) broken += indent + item + ",\n";
    return broken + std::string(2 * depth, ' ') + "}";
  }

  lua_State* L_;
  std::vector<const void*> open_;
};

}  // namespace

std::string pretty(lua_State* L, int index) {
  return Printer(L).value(index, 0, false);
}

}  // namespace hoplab::lua
