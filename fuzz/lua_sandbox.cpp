#include "lua_sandbox.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>

#include "hoplab/core/interrupt.hpp"
#include "hoplab/lua/runtime.hpp"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr int kInstructionBudget = 5'000'000;
constexpr int kHookEvery = 1000;
constexpr std::size_t kMemoryBudget = std::size_t{256} << 20;
constexpr auto kTimeBudget = std::chrono::milliseconds(500);

fs::path work_dir;
std::atomic<Clock::rep> deadline{0};  // 0: no input running
int instructions_left = 0;

struct Memory {
  lua_Alloc original;
  void* original_data;
  std::size_t used = 0;
};

void* capped_alloc(void* data, void* block, std::size_t old_size, std::size_t new_size) {
  auto* memory = static_cast<Memory*>(data);
  const std::size_t old_bytes = block ? old_size : 0;
  if (new_size > old_bytes && memory->used - old_bytes + new_size > kMemoryBudget) return nullptr;
  void* result = memory->original(memory->original_data, block, old_size, new_size);
  if (result || new_size == 0) memory->used = memory->used - old_bytes + new_size;
  return result;
}

void budget_hook(lua_State* L, lua_Debug*) {
  instructions_left -= kHookEvery;
  if (instructions_left <= 0 || hoplab::interrupt_requested())
    luaL_error(L, "fuzz budget exhausted");
}

// coroutine.create with the budget hook on the new thread (hooks are per thread).
int hooked_create(lua_State* L) {
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, 1);
  if (lua_State* thread = lua_tothread(L, -1))
    lua_sethook(thread, budget_hook, LUA_MASKCOUNT, kHookEvery);
  return 1;
}

int quiet_print(lua_State* L) {
  for (int i = 1, n = lua_gettop(L); i <= n; ++i) luaL_tolstring(L, i, nullptr);
  return 0;
}

// load(chunk, name, mode, env) with the mode forced to text.
int text_load(lua_State* L) {
  lua_settop(L, 4);
  lua_pushliteral(L, "t");
  lua_replace(L, 3);
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, 4, LUA_MULTRET);
  return lua_gettop(L);
}

void sandbox(lua_State* L) {
  for (const char* name : {"io", "require", "package", "dofile", "loadfile", "debug"}) {
    lua_pushnil(L);
    lua_setglobal(L, name);
  }
  lua_getglobal(L, "os");
  for (const char* name : {"execute", "exit", "remove", "rename", "tmpname", "setlocale"}) {
    lua_pushnil(L);
    lua_setfield(L, -2, name);
  }
  lua_pop(L, 1);
  lua_getglobal(L, "coroutine");
  lua_getfield(L, -1, "create");
  lua_pushcclosure(L, hooked_create, 1);
  lua_setfield(L, -2, "create");
  // coroutine.wrap on top of the hooked create, so wrapped coroutines are budgeted too.
  luaL_dostring(L,
                "local create, resume = coroutine.create, coroutine.resume\n"
                "coroutine.wrap = function(f) local co = create(f) return function(...)\n"
                "  local r = table.pack(resume(co, ...))\n"
                "  if not r[1] then error(r[2], 2) end\n"
                "  return table.unpack(r, 2, r.n) end end");
  lua_pop(L, 1);
  lua_pushcfunction(L, quiet_print);
  lua_setglobal(L, "print");
  lua_getglobal(L, "load");
  lua_pushcclosure(L, text_load, 1);
  lua_setglobal(L, "load");
}

// Raises the interrupt flag when an input overruns its wall-time budget.
void watchdog() {
  while (true) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const Clock::rep due = deadline.load();
    if (due != 0 && Clock::now().time_since_epoch().count() > due) hoplab::request_interrupt();
  }
}

void empty_work_dir() {
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(work_dir, error)) fs::remove_all(entry, error);
}

}  // namespace

namespace hoplab::fuzz {

void init_sandbox(const char* target) {
  std::string pattern = std::string("/tmp/hoplab-fuzz-") + target + "-XXXXXX";
  work_dir = mkdtemp(pattern.data());  // libFuzzer reads its corpus paths after this: no chdir
  std::atexit([] {
    std::error_code error;
    fs::remove_all(work_dir, error);
  });
  setenv("PATH", "/nonexistent-hoplab-fuzz", 1);
  std::thread(watchdog).detach();
}

void run_sandboxed(const char* text, std::size_t size) {
  hoplab::clear_interrupt();
  Memory memory{};  // outlives the Runtime, whose lua_close still allocates and frees
  {
    hoplab::lua::RunContext context;
    context.out_dir = work_dir;
    context.command_line = "hoplab-fuzz";
    context.confined = true;  // absolute paths refused, relative ones land in work_dir
    hoplab::lua::Runtime runtime(context);
    lua_State* L = runtime.state();
    memory.original = lua_getallocf(L, &memory.original_data);
    memory.used = static_cast<std::size_t>(lua_gc(L, LUA_GCCOUNT, 0)) * 1024;
    lua_setallocf(L, capped_alloc, &memory);
    sandbox(L);
    if (luaL_loadbufferx(L, text, size, "=fuzz", "t") == LUA_OK) {
      instructions_left = kInstructionBudget;
      deadline = (Clock::now() + kTimeBudget).time_since_epoch().count();
      lua_sethook(L, budget_hook, LUA_MASKCOUNT, kHookEvery);
      runtime.call(0, 0);
      // Finalizers run at lua_close: still budgeted (a __gc that loops would hang it).
      lua_sethook(L, budget_hook, LUA_MASKCOUNT, kHookEvery);
    }
    lua_settop(L, 0);
  }
  deadline = 0;
  hoplab::clear_interrupt();
  empty_work_dir();
}

}  // namespace hoplab::fuzz
