#include <chrono>
#include <csignal>
#include <thread>

#include "hoplab/core/interrupt.hpp"
#include "hoplab/lua/binding.hpp"
#include "lua_fixture.hpp"

namespace hoplab::lua {
namespace {

using RuntimeTest = LuaTest;

TEST_F(RuntimeTest, HopBasics) {
  EXPECT_EQ(eval("return hop.deg(180) == math.pi"), "true");
  EXPECT_EQ(eval("return math.abs(hop.todeg(hop.deg(17.8)) - 17.8) < 1e-12"), "true");
  EXPECT_EQ(eval("return hop.version"), HOPLAB_VERSION);
  EXPECT_EQ(error_of("hop.deg('x')"), "test:1: hop.deg: degrees must be a number, got \"x\"");
  EXPECT_EQ(error_of("hop.deg(0/0)"), "test:1: hop.deg: degrees must be finite, got nan");
}

TEST_F(RuntimeTest, ParamsAndArgs) {
  runtime_.set_params({{"k", "4000"}, {"name", "fig2"}, {"tiny", "1e-3"}, {"nan", "nan"}});
  runtime_.set_args("hoplab", "x.lua", {"a", "b"});
  EXPECT_EQ(eval("return math.type(params.k)"), "integer");
  EXPECT_EQ(eval("return params.tiny * 1000"), "1.0");
  EXPECT_EQ(eval("return params.name"), "fig2");
  EXPECT_EQ(eval("return type(params.nan)"), "string");
  EXPECT_EQ(eval("return arg[0] .. arg[1] .. arg[2] .. arg[-1]"), "x.luaabhoplab");
}

// Issue 24: --set alphas=16,18,20 arrived as the string "16,18,20".
TEST_F(RuntimeTest, ParamsWithCommasAreLists) {
  runtime_.set_params({{"alphas", "16,18.5,20"}, {"names", "a,b"}, {"one", "7"}});
  EXPECT_EQ(eval("return #params.alphas .. ' ' .. math.type(params.alphas[1]) .. ' ' .. "
                 "params.alphas[1] + params.alphas[2] + params.alphas[3]"),
            "3 integer 54.5");
  EXPECT_EQ(eval("return params.names[2] .. type(params.one)"), "bnumber");
  EXPECT_EQ(runtime_.context().params.at("alphas").dump(), "[16.0,18.5,20.0]");
  EXPECT_EQ(runtime_.context().params.at("names").dump(), "[\"a\",\"b\"]");
}

// A C++ loop that only stops when Ctrl-C is polled, as long physics loops do.
int spin_until_interrupted(lua_State*) {
  while (true) {
    poll_interrupt();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

TEST_F(RuntimeTest, CtrlCStopsALongCppLoopAndLuaLoops) {
  clear_interrupt();
  lua_pushcfunction(L(), protected_function<spin_until_interrupted>);
  lua_setglobal(L(), "spin");
  for (const char* chunk : {"spin()", "while true do end"}) {
    std::thread sender([] {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      std::raise(SIGINT);
    });
    std::string error = error_of(chunk);
    sender.join();
    EXPECT_NE(error.find("interrupted"), std::string::npos) << chunk << ": " << error;
    EXPECT_FALSE(interrupt_requested());   // raising the interrupt error cleared the request
    EXPECT_EQ(eval("return 1 + 1"), "2");  // the state is usable again
  }
}

TEST_F(RuntimeTest, CppExceptionsBecomeLuaErrorsCatchableByPcall) {
  EXPECT_EQ(eval("local ok, e = pcall(hop.trace, {columns = {}}) return e"),
            "hop.trace: columns must be a non-empty list, got an empty one");
  EXPECT_EQ(eval("return select('#', pcall(hop.deg))"), "2");
}

}  // namespace
}  // namespace hoplab::lua
