// The binding framework and the Trace binding: options checking, userdata classes, docs.
#include "hoplab/lua/binding.hpp"

#include "hoplab/lua/args.hpp"
#include "lua_fixture.hpp"

namespace hoplab::lua {
namespace {

using BindingTest = LuaTest;

int read_options(lua_State* L) {
  Options options(L, 1);
  double k = options.number("k", 4000);
  std::string spring = options.choice("spring", "linear", {"linear", "rectified"});
  options.finish();
  lua_pushnumber(L, k);
  lua_pushstring(L, spring.c_str());
  return 2;
}

class OptionsTest : public LuaTest {
 protected:
  // Registered as hop.example: errors carry the name the function was registered under.
  void SetUp() override {
    lua_pushglobaltable(L());
    set_function(L(), -1, "example", protected_function<read_options>,
                 {"hop.example{k=4000, spring=\"linear\"}", "an example"});
    lua_pop(L(), 1);
  }
};

TEST_F(OptionsTest, DefaultsAndValues) {
  EXPECT_EQ(eval("return select(1, example{})"), "4000.0");
  EXPECT_EQ(eval("return select(2, example{k = 1, spring = 'rectified'})"), "rectified");
}

TEST_F(OptionsTest, ErrorsNameFunctionParameterRuleAndValue) {
  EXPECT_EQ(error_of("example(5)"),
            "test:1: hop.example: argument #1 must be a table of options, got 5");
  EXPECT_EQ(error_of("example{k = 'x'}"), "test:1: hop.example: k must be a number, got \"x\"");
  EXPECT_EQ(error_of("example{k = 1/0}"), "test:1: hop.example: k must be finite, got inf");
  EXPECT_EQ(error_of("example{spring = 'cubic'}"),
            "test:1: hop.example: spring must be one of \"linear\", \"rectified\", got \"cubic\"");
  EXPECT_EQ(error_of("example{kk = 1}"),
            "test:1: hop.example: unknown option kk (known: k, spring)");
}

TEST_F(BindingTest, TraceObject) {
  EXPECT_EQ(eval("local t = hop.trace{columns = {'t', 'y'}} t:push{t = 0, y = 1} t:push{1, 2} "
                 "return #t .. ' ' .. t:column('y')[2] .. ' ' .. t:row(-1).t"),
            "2 2.0 1.0");
  EXPECT_EQ(eval("return tostring(hop.trace{columns = {'t', 'y'}})"), "hop.Trace(0 rows: t, y)");
  EXPECT_EQ(eval("local t = hop.trace{columns = {'a'}} t:push{0/0} return t:column('a')[1] ~= "
                 "t:column('a')[1]"),
            "true");  // NaN is allowed and kept
  EXPECT_EQ(eval("return getmetatable(hop.trace{columns = {'a'}}).__name"), "hop.Trace");
}

TEST_F(BindingTest, TraceBadInput) {
  EXPECT_EQ(error_of("hop.trace{columns = 5}"),
            "test:1: hop.trace: columns must be a list of strings, got 5");
  EXPECT_EQ(error_of("hop.trace{columns = {'a', 3}}"),
            "test:1: hop.trace: columns[2] must be a string, got 3");
  EXPECT_EQ(error_of("hop.trace{columns = {'a', 'b'}, data = {a = {1, 2}, b = {1}}}"),
            "test:1: hop.trace: data must be columns of equal length, got a has 2 rows, b has 1");
  EXPECT_EQ(error_of("local t = hop.trace{columns = {'a', 'b'}} t:push{a = 1}"),
            "test:1: trace:push: row is missing column \"b\" (columns: a, b)");
  EXPECT_EQ(error_of("local t = hop.trace{columns = {'a'}} t:push{a = 'x'}"),
            "test:1: trace:push: a must be a number, got \"x\"");
  EXPECT_EQ(error_of("local t = hop.trace{columns = {'a'}} t:push{1, 2}"),
            "test:1: trace:push: row must be 1 values, got 2");
  EXPECT_EQ(error_of("local t = hop.trace{columns = {'a'}} t.push(5, {})"),
            "test:1: trace:push: self must be a hop.Trace, got number");
  EXPECT_EQ(error_of("local t = hop.trace{columns = {'a'}} t:column('b')"),
            "test:1: trace:column: name must be a column of this trace, got \"b\"");
}

TEST_F(BindingTest, DocsFeedHelp) {
  lua_getglobal(L(), "hop");
  lua_getfield(L(), -1, "trace");
  FunctionDoc doc = find_function_doc(L(), -1);
  EXPECT_NE(doc.signature.find("hop.trace{columns"), std::string::npos);
  EXPECT_FALSE(doc.summary.empty());
  lua_settop(L(), 0);
  ASSERT_EQ(eval("t = hop.trace{columns = {'a'}} return 1"), "1");
  lua_getglobal(L(), "t");
  auto methods = class_methods(L(), -1);
  ASSERT_FALSE(methods.empty());
  EXPECT_EQ(methods.front().first, "push");
  for (const auto& [name, method] : methods) EXPECT_FALSE(method.summary.empty()) << name;
  lua_settop(L(), 0);
}

}  // namespace
}  // namespace hoplab::lua
