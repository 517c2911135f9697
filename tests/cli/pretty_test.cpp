#include "pretty.hpp"

#include "lua/lua_fixture.hpp"

namespace hoplab::lua {
namespace {

class PrettyTest : public LuaTest {
 protected:
  std::string show(const std::string& expression) {
    std::string chunk = "return " + expression;
    luaL_loadbuffer(L(), chunk.data(), chunk.size(), "=test");
    EXPECT_EQ(runtime_.call(0, 1), LUA_OK);
    std::string text = pretty(L(), -1);
    lua_settop(L(), 0);
    return text;
  }
};

TEST_F(PrettyTest, TablesAreReadable) {
  EXPECT_EQ(show("{1, 2, 3}"), "{1, 2, 3}");
  EXPECT_EQ(show("{y = 0.5, vx = 2.5, ok = true}"), "{ok = true, vx = 2.5, y = 0.5}");
  EXPECT_EQ(show("{1, {a = 'x'}, [10] = 2, ['two words'] = 3}"),
            "{1, {a = \"x\"}, [\"two words\"] = 3, [10] = 2}");  // keys sorted as text
  EXPECT_EQ(show("{}"), "{}");
  EXPECT_EQ(show("'top-level strings print raw'"), "top-level strings print raw");
  EXPECT_EQ(show("(function() local t = {} t.self = t return t end)()"), "{self = <cycle>}");
  EXPECT_EQ(show("hop.trace{columns = {'t'}}"), "hop.Trace(0 rows: t)");
}

TEST_F(PrettyTest, LongTablesBreakLinesAndTruncate) {
  std::string text =
      show("(function() local t = {} for i = 1, 100 do t[i] = i end return t end)()");
  EXPECT_NE(text.find("... (60 more)"), std::string::npos);
  EXPECT_NE(text.find('\n'), std::string::npos);
}

}  // namespace
}  // namespace hoplab::lua
