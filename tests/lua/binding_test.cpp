// The binding framework and the Trace binding: options checking, userdata classes, docs.
#include "hoplab/lua/binding.hpp"

#include "hoplab/lua/args.hpp"
#include "lua_fixture.hpp"

namespace hoplab::lua {
namespace {

using BindingTest = LuaTest;

const FunctionSpec& example_spec() {
  static const FunctionSpec spec{
      "hop.example",
      "an example",
      {number("k", "N/m", "4000", "stiffness", Rule::positive()),
       choice("spring", "linear", {"linear", "rectified"}, "law"),
       integer("n", "3", "count", Rule::whole(1, 10)), value("undeclared_type", "x", "none", "")}};
  return spec;
}

int read_options(lua_State* L) {
  Options options(L, 1, example_spec());
  double k = options.number("k");
  std::string spring = options.choice("spring");
  options.integer("n");
  options.finish();
  lua_pushnumber(L, k);
  lua_pushstring(L, spring.c_str());
  return 2;
}

// Reads an option its spec does not declare: a programming error, never a silent default.
int read_undocumented(lua_State* L) {
  Options options(L, 1, example_spec());
  options.number("kk");
  return 0;
}

class OptionsTest : public LuaTest {
 protected:
  // Registered as hop.example: errors carry the name the function was registered under.
  void SetUp() override {
    lua_pushglobaltable(L());
    set_function(L(), -1, "example", protected_function<read_options>, example_spec());
    set_function(L(), -1, "undocumented", protected_function<read_undocumented>, example_spec());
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
  EXPECT_EQ(error_of("example{k = 1/0}"), "test:1: hop.example: k must be finite and > 0, got inf");
  EXPECT_EQ(error_of("example{spring = 'cubic'}"),
            "test:1: hop.example: spring must be one of \"linear\", \"rectified\", got \"cubic\"");
  EXPECT_EQ(error_of("example{kk = 1}"),
            "test:1: hop.example: unknown option kk; did you mean 'k'? (known: k, spring, n, "
            "undeclared_type)");
  EXPECT_EQ(error_of("example{k = -1}"), "test:1: hop.example: k must be > 0, got -1");
  EXPECT_EQ(error_of("example{n = 2.5}"),
            "test:1: hop.example: n must be a whole number in [1, 10], got 2.5");
  EXPECT_EQ(error_of("example{n = 3e9}"),
            "test:1: hop.example: n must be a whole number in [1, 10], got 3e9");
}

TEST_F(OptionsTest, ReadingAnUndeclaredOptionIsAProgrammingError) {
  EXPECT_NE(error_of("undocumented{}").find("option kk is read but not documented"),
            std::string::npos);
}

// Options reads fields raw: an __index on the options table never runs.
TEST_F(OptionsTest, ReadsRawAndNeverRunsMetamethods) {
  EXPECT_EQ(eval("local t = setmetatable({}, {__index = function() error('ran') end}) "
                 "return select(1, example(t))"),
            "4000.0");
}

TEST_F(BindingTest, TraceObject) {
  EXPECT_EQ(eval("local t = hop.trace{columns = {'t', 'y'}} t:push{t = 0, y = 1} t:push{1, 2} "
                 "return #t .. ' ' .. t:column('y')[2] .. ' ' .. t:row(-1).t"),
            "2 2.0 1.0");
  EXPECT_EQ(eval("return tostring(hop.trace{columns = {'t', 'y'}})"), "hop.Trace(0 rows: t, y)");
  EXPECT_EQ(eval("local t = hop.trace{columns = {'a'}} t:push{0/0} return t:column('a')[1] ~= "
                 "t:column('a')[1]"),
            "true");  // NaN is allowed and kept
  // The metatable is locked: scripts see the class name only.
  EXPECT_EQ(eval("return getmetatable(hop.trace{columns = {'a'}})"), "hop.Trace");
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
            "test:1: trace:push: self must be a hop.Trace, got 5");
  EXPECT_EQ(error_of("local t = hop.trace{columns = {'a'}} t:column('b')"),
            "test:1: trace:column: name must be a column of this trace (a), got \"b\"");
}

TEST_F(BindingTest, SpecsFeedHelp) {
  lua_getglobal(L(), "hop");
  lua_getfield(L(), -1, "trace");
  Registered found = find_registered(L(), -1);
  ASSERT_NE(found.spec, nullptr);
  EXPECT_EQ(found.name, "hop.trace");
  EXPECT_EQ(signature(*found.spec).rfind("hop.trace{columns=", 0), 0u);
  EXPECT_FALSE(found.spec->summary.empty());
  lua_settop(L(), 0);
  ASSERT_EQ(eval("t = hop.trace{columns = {'a'}} return 1"), "1");
  lua_getglobal(L(), "t");
  auto methods = class_methods(L(), -1);
  ASSERT_FALSE(methods.empty());
  EXPECT_EQ(methods.front().name, "trace:push");
  for (const auto& method : methods) {
    ASSERT_NE(method.spec, nullptr) << method.name;
    EXPECT_FALSE(method.spec->summary.empty()) << method.name;
  }
  lua_settop(L(), 0);
}

}  // namespace
}  // namespace hoplab::lua
