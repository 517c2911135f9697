#include "completion.hpp"

#include "lua/lua_fixture.hpp"

namespace hoplab::lua {
namespace {

using CompletionTest = LuaTest;
using Names = std::vector<std::string>;

TEST_F(CompletionTest, GlobalsFieldsAndMethods) {
  ASSERT_EQ(eval("tr = hop.trace{columns = {'a'}} return 1"), "1");
  EXPECT_EQ(completions(L(), "hop.tr"), Names{"hop.trace"});
  EXPECT_EQ(completions(L(), "tr:co"), (Names{"tr:column", "tr:columns"}));
  EXPECT_EQ(completions(L(), "tr.cs"), Names{"tr.csv"});
  auto globals = completions(L(), "he");
  EXPECT_EQ(globals, Names{"help"});
  auto keywords = completions(L(), "whi");
  EXPECT_EQ(keywords, Names{"while"});
  EXPECT_TRUE(completions(L(), "nosuch.x").empty());
  EXPECT_TRUE(completions(L(), "hop.deg.x").empty());
  EXPECT_EQ(lua_gettop(L()), 0);  // the stack is left as it was
}

TEST_F(CompletionTest, SurvivesAnIndexThatRaises) {
  ASSERT_EQ(eval("trap = setmetatable({}, {__index = function() error('trap') end}) "
                 "debug.setmetatable(trap, setmetatable({}, {__index = function() "
                 "error('deeper') end})) return 1"),
            "1");
  EXPECT_TRUE(protected_completions(L(), "trap:x").empty());
  EXPECT_EQ(protected_completions(L(), "hop.tra"), std::vector<std::string>{"hop.trace"});
}

// Issue 24: Tab did not complete option keys inside a call's table.
TEST_F(CompletionTest, OptionKeysInsideACallsTable) {
  ASSERT_EQ(eval("s = hop.slip{} return 1"), "1");
  EXPECT_EQ(completions(L(), "k", "hop.slip{").front(), "k = ");
  const Names slip = completions(L(), "l", "x = hop.slip{m = 5.4, ");
  EXPECT_EQ(slip.front(), "l0 = ");
  EXPECT_EQ(completions(L(), "v", "s:step{y = 0.5, ").front(), "vx = ");
  EXPECT_EQ(completions(L(), "ma", "hop.terrain.random_steps({seed = 1, ").front(),
            "max_height = ");
  EXPECT_EQ(completions(L(), "wh", "hop.slip{} "), Names{"while"});  // the table is closed
  EXPECT_EQ(completions(L(), "wh", "hop.deg("), Names{"while"});     // positional: no keys
  EXPECT_EQ(completions(L(), "zz", "nosuch{"), Names{});
  EXPECT_EQ(lua_gettop(L()), 0);
}

}  // namespace
}  // namespace hoplab::lua
