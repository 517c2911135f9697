// hop.range(a, b, n): n evenly spaced numbers from a to b, both ends included.
#include <cmath>

#include "hoplab/core/errors.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/binding.hpp"
#include "hoplab/lua/bindings.hpp"

namespace hoplab::lua {
namespace {

int range(lua_State* L) {
  const double a = check_number(L, 1, "a");
  const double b = check_number(L, 2, "b");
  const double n = check_number(L, 3, "n");
  if (n != std::floor(n) || n < 2 || n > 1e7)
    throw InputError("n", "a whole number in [2, 1e7]", format_number(n));
  const auto count = static_cast<lua_Integer>(n);
  lua_createtable(L, static_cast<int>(count), 0);
  for (lua_Integer i = 0; i < count; ++i) {
    // The last value is b itself, not a + (b - a) rounded.
    lua_pushnumber(L, i == count - 1 ? b : a + (b - a) * static_cast<double>(i) / (n - 1));
    lua_rawseti(L, -2, i + 1);
  }
  return 1;
}

}  // namespace

void open_range(lua_State* L, int hop) {
  set_function(L, hop, "range", protected_function<range>,
               {"hop.range(a, b, n) -> {a, ..., b}",
                "n evenly spaced numbers from a to b, both included (sweep axes, heights)"});
}

}  // namespace hoplab::lua
