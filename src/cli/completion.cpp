#include "completion.hpp"

#include <algorithm>
#include <cctype>

#include "hoplab/lua/binding.hpp"
#include "hoplab/lua/spec.hpp"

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

// The callee of the innermost table left open in `before` ("hop.slip{m = 5, " -> "hop.slip",
// "s:step({y = 1, " -> "s:step"), or "" when the cursor is not inside a call's table. Strings
// and comments are not parsed: a brace inside a string on the line can mislead it.
std::string open_call(const std::string& before) {
  int depth = 0;
  for (std::size_t i = before.size(); i-- > 0;) {
    const char c = before[i];
    if (c == '}' || c == ')') ++depth;
    if ((c == '{' || c == '(') && depth-- == 0) {
      if (c != '{') return "";
      std::size_t end = i;
      while (end > 0 && before[end - 1] == ' ') --end;
      if (end > 0 && before[end - 1] == '(') --end;  // f({ ... })
      std::size_t start = end;
      while (start > 0 &&
             (std::isalnum(static_cast<unsigned char>(before[start - 1])) ||
              before[start - 1] == '_' || before[start - 1] == '.' || before[start - 1] == ':'))
        --start;
      return before.substr(start, end - start);
    }
  }
  return "";
}

// Pushes the function `callee` names ("hop.slip", "s:step": the method of the object s), or
// nil; raw lookups only.
void push_callee(lua_State* L, const std::string& callee) {
  const std::size_t colon = callee.find(':');
  push_path(L, callee.substr(0, colon));
  if (colon == std::string::npos) return;
  if (!lua_getmetatable(L, -1)) {
    lua_pop(L, 1);
    lua_pushnil(L);
    return;
  }
  lua_pushstring(L, "__index");
  lua_rawget(L, -2);
  if (lua_istable(L, -1)) {
    lua_pushstring(L, callee.substr(colon + 1).c_str());
    lua_rawget(L, -2);
  } else {
    lua_pushnil(L);
  }
  lua_replace(L, -4);
  lua_pop(L, 2);
}

// The option keys of the hoplab function whose table is open in `before` that start with `stem`,
// as "key = ".
void add_option_keys(lua_State* L, const std::string& before, const std::string& stem,
                     std::vector<std::string>& out) {
  const std::string callee = open_call(before);
  if (callee.empty()) return;
  push_callee(L, callee);
  const Registered found = find_registered(L, -1);
  lua_pop(L, 1);
  if (!found.spec || found.spec->shape != CallShape::options) return;
  for (const Param& param : found.spec->params)
    if (param.name.compare(0, stem.size(), stem) == 0) out.push_back(param.name + " = ");
}

}  // namespace

std::vector<std::string> completions(lua_State* L, const std::string& word,
                                     const std::string& before) {
  if (word.find_first_of(".:") == std::string::npos) {
    std::vector<std::string> keys;
    const int top = lua_gettop(L);
    add_option_keys(L, before, word, keys);
    lua_settop(L, top);
    if (!keys.empty()) {  // inside a call's table: its keys first, then the usual names
      std::vector<std::string> names = completions(L, word);
      keys.insert(keys.end(), names.begin(), names.end());
      return keys;
    }
  }
  return completions(L, word);
}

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
  const std::string* before;
  std::vector<std::string>* matches;
};

int complete_request(lua_State* L) {
  auto* request = static_cast<CompletionRequest*>(lua_touserdata(L, 1));
  *request->matches = completions(L, *request->word, *request->before);
  return 0;
}

}  // namespace

std::vector<std::string> protected_completions(lua_State* L, const std::string& word,
                                               const std::string& before) {
  std::vector<std::string> matches;
  CompletionRequest request{&word, &before, &matches};
  lua_pushcfunction(L, complete_request);
  lua_pushlightuserdata(L, &request);
  if (lua_pcall(L, 1, 0, 0) != LUA_OK) {
    lua_pop(L, 1);
    matches.clear();
  }
  return matches;
}

}  // namespace hoplab::lua
