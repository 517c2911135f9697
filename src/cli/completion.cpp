#include "completion.hpp"

#include <algorithm>
#include <cctype>

namespace hoplab::lua {
namespace {

const char* const kKeywords[] = {"and",   "break", "do",       "else", "elseif", "end",
                                 "false", "for",   "function", "goto", "if",     "in",
                                 "local", "nil",   "not",      "or",   "repeat", "return",
                                 "then",  "true",  "until",    "while"};

bool is_name(const std::string& text) {
  if (text.empty() || std::isdigit(static_cast<unsigned char>(text[0]))) return false;
  return std::all_of(text.begin(), text.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

// Pushes the value of a dotted path ("hop", "hop.terrain"), or nil.
void push_path(lua_State* L, const std::string& path) {
  lua_pushglobaltable(L);
  std::size_t start = 0;
  while (true) {
    std::size_t dot = path.find('.', start);
    std::string part =
        path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!is_name(part) || !lua_istable(L, -1)) {
      lua_pop(L, 1);
      lua_pushnil(L);
      return;
    }
    lua_pushstring(L, part.c_str());
    lua_rawget(L, -2);
    lua_remove(L, -2);
    if (dot == std::string::npos) return;
    start = dot + 1;
  }
}

// Adds the string keys of the table at `index` that start with `stem`.
void add_keys(lua_State* L, int index, const std::string& stem, const std::string& prefix,
              bool functions_only, std::vector<std::string>& out) {
  index = lua_absindex(L, index);
  if (!lua_istable(L, index)) return;
  lua_pushnil(L);
  while (lua_next(L, index)) {
    if (lua_type(L, -2) == LUA_TSTRING) {
      std::string key = lua_tostring(L, -2);
      bool wanted = !functions_only || lua_isfunction(L, -1);
      if (wanted && is_name(key) && key.compare(0, stem.size(), stem) == 0)
        out.push_back(prefix + key);
    }
    lua_pop(L, 1);
  }
}

// Adds the methods of the object on top of the stack (its metatable's __index table).
void add_methods(lua_State* L, const std::string& stem, const std::string& prefix,
                 std::vector<std::string>& out) {
  if (!lua_getmetatable(L, -1)) return;
  lua_getfield(L, -1, "__index");
  add_keys(L, -1, stem, prefix, true, out);
  lua_pop(L, 2);
}

}  // namespace

std::vector<std::string> completions(lua_State* L, const std::string& word) {
  int top = lua_gettop(L);
  std::vector<std::string> out;
  std::size_t split = word.find_last_of(".:");
  if (split == std::string::npos) {
    lua_pushglobaltable(L);
    add_keys(L, -1, word, "", false, out);
    for (const char* keyword : kKeywords)
      if (std::string(keyword).compare(0, word.size(), word) == 0) out.emplace_back(keyword);
  } else {
    std::string stem = word.substr(split + 1);
    std::string prefix = word.substr(0, split + 1);
    push_path(L, word.substr(0, split));
    if (word[split] == ':') {
      add_methods(L, stem, prefix, out);
    } else {
      add_keys(L, -1, stem, prefix, false, out);
      if (lua_isuserdata(L, -1)) add_methods(L, stem, prefix, out);
    }
  }
  lua_settop(L, top);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

namespace {

struct CompletionRequest {
  const std::string* word;
  std::vector<std::string>* matches;
};

int complete_request(lua_State* L) {
  auto* request = static_cast<CompletionRequest*>(lua_touserdata(L, 1));
  *request->matches = completions(L, *request->word);
  return 0;
}

}  // namespace

std::vector<std::string> protected_completions(lua_State* L, const std::string& word) {
  std::vector<std::string> matches;
  CompletionRequest request{&word, &matches};
  lua_pushcfunction(L, complete_request);
  lua_pushlightuserdata(L, &request);
  if (lua_pcall(L, 1, 0, 0) != LUA_OK) {
    lua_pop(L, 1);
    matches.clear();
  }
  return matches;
}

}  // namespace hoplab::lua
