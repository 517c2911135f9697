// hop.range(a, b, n): n evenly spaced numbers from a to b, both ends included.
#include <cmath>

#include "bindings.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/binding.hpp"

namespace hoplab::lua {
namespace {

const FunctionSpec& range_spec() {
  static const FunctionSpec spec{
      "hop.range",
      "n evenly spaced numbers from a to b, both included (sweep axes, heights)",
      {number("a", "", Param::kRequired, "the first value"),
       number("b", "", Param::kRequired, "the last value"),
       integer("n", Param::kRequired, "how many", Rule::whole(2, 1e7))},
      CallShape::positional,
      "a list {a, ..., b}",
      nullptr,
      nullptr,
      "alphas = hop.range(hop.deg(15), hop.deg(30), 16)"};
  return spec;
}

int range(lua_State* L) {
  Arguments args(L, range_spec());
  const double a = args.number(1);
  const double b = args.number(2);
  const int n = args.integer(3);
  // When b - a overflows (a = -1e308, b = 1e308), the spacing comes from each end's share.
  const double width = b - a;
  const double step = b / (n - 1) - a / (n - 1);
  lua_createtable(L, n, 0);
  for (int i = 0; i < n; ++i) {
    // The last value is b itself, not a + (b - a) rounded.
    const double value = std::isfinite(width) ? a + width * i / (n - 1) : a + step * i;
    lua_pushnumber(L, i == n - 1 ? b : value);
    lua_rawseti(L, -2, i + 1);
  }
  return 1;
}

}  // namespace

void open_range(lua_State* L, int hop) {
  set_function(L, hop, "range", protected_function<range>, range_spec());
}

}  // namespace hoplab::lua
