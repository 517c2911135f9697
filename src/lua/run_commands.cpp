#include "hoplab/lua/run_commands.hpp"

#include <cmath>
#include <memory>
#include <stdexcept>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/interrupt.hpp"
#include "hoplab/lua/planner_arg.hpp"
#include "hoplab/lua/values.hpp"

namespace hoplab::lua {
namespace {

// Holds the value on top of the stack (popped) in the registry until destroyed.
struct RegistryRef {
  explicit RegistryRef(lua_State* state) : L(state), ref(luaL_ref(state, LUA_REGISTRYINDEX)) {}
  ~RegistryRef() { luaL_unref(L, LUA_REGISTRYINDEX, ref); }
  RegistryRef(const RegistryRef&) = delete;
  RegistryRef& operator=(const RegistryRef&) = delete;
  lua_State* L;
  int ref;
};

// alpha = number, or function(hop, apex) -> number called before each touchdown.
CommandLaw read_command_law(Options& options, const StepCommand& fixed) {
  lua_State* L = options.state();
  int type = options.push("alpha");
  if (type == LUA_TNUMBER) {
    StepCommand command = fixed;
    command.alpha = check_number(L, -1, "alpha");
    lua_pop(L, 1);
    // A fixed alpha out of range is bad input, found before the run starts.
    if (!(std::abs(command.alpha) < M_PI / 2))
      throw InputError("alpha", "in (-pi/2, pi/2)", format_number(command.alpha));
    return [command](int, const Apex&) { return command; };
  }
  if (type != LUA_TFUNCTION)
    throw InputError("alpha", "a number (rad) or a function(hop, apex) returning one",
                     describe_value(L, -1));
  // The function stays referenced from the registry while the law exists.
  auto function = std::make_shared<RegistryRef>(L);
  // Its errors end the run at that hop (CommandFailure), with the hops before it kept.
  return [L, fixed, function](int hop, const Apex& apex) {
    lua_rawgeti(L, LUA_REGISTRYINDEX, function->ref);
    lua_pushinteger(L, hop);
    push_record(L, {{"x", apex.x}, {"y", apex.y}, {"vx", apex.vx}});
    if (lua_pcall(L, 2, 1, 0) != LUA_OK) {
      const std::string message =
          lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : describe_value(L, -1);
      lua_pop(L, 1);
      if (interrupt_requested()) throw Interrupted();
      throw CommandFailure(Failure::command_error, "the alpha function raised: " + message);
    }
    const std::string got = describe_value(L, -1);
    const bool is_number = lua_type(L, -1) == LUA_TNUMBER;
    StepCommand command = fixed;
    command.alpha = is_number ? lua_tonumber(L, -1) : 0.0;
    lua_pop(L, 1);
    if (!is_number)
      throw CommandFailure(Failure::command_error,
                           "the alpha function must return a number (rad), got " + got);
    return command;
  };
}

}  // namespace

RunCommands::RunCommands(Options& options, const Apex& start, const Terrain& terrain, int hops) {
  lua_State* L = options.state();
  DeadbeatPlanner* planner = nullptr;
  if (options.push("planner") != LUA_TNIL) planner = &check_planner(L, -1);
  lua_pop(L, 1);
  if (planner) {
    for (const char* fixed : {"alpha", "k", "dE"})
      if (options.has(fixed))
        throw InputError(fixed, "left to the planner (it is given planner=)", "a value");
    options.push("commands");
    commands_.emplace(read_commands(L, -1, start));
    lua_pop(L, 1);
    law_ = planned_command_law(*planner, *commands_, terrain, &plans_, hops);
  } else {
    if (options.has("commands"))
      throw InputError("commands", "given with a planner (planner=)", "no planner");
    StepCommand fixed;
    fixed.k = options.number("k");
    fixed.dE = options.number("dE", 0.0);
    law_ = read_command_law(options, fixed);
  }
  recorded_ = [this](int hop, const Apex& apex) {
    used_.push_back(law_(hop, apex));
    return used_.back();
  };
}

void RunCommands::set_hop_fields(lua_State* L, std::size_t index) const {
  if (index < used_.size()) {
    set_number(L, "alpha", used_[index].alpha);
    set_number(L, "dE", used_[index].dE);
    if (used_[index].k) set_number(L, "k", *used_[index].k);
  }
  if (index < plans_.size()) {
    lua_pushboolean(L, plans_[index].adjusted);
    lua_setfield(L, -2, "adjusted");
    push_plan(L, plans_[index]);
    lua_setfield(L, -2, "plan");
  }
}

void push_run_outcome(lua_State* L, bool ok, Failure failure, const std::string& detail, int hop) {
  lua_createtable(L, 0, 5);
  lua_pushboolean(L, ok);
  lua_setfield(L, -2, "ok");
  if (!ok) {
    lua_pushstring(L, failure_name(failure));
    lua_setfield(L, -2, "failure");
    lua_pushstring(L, detail.c_str());
    lua_setfield(L, -2, "reason");
    lua_pushinteger(L, hop);
    lua_setfield(L, -2, "hop");
  }
}

void raise_if_interrupted(lua_State* L, Failure failure, int hop) {
  if (failure != Failure::interrupted) return;
  // The interrupt hook would raise "interrupted" at the next instruction and lose the result;
  // this raises it instead, once, after keeping the result where the user can get it.
  lua_sethook(L, nullptr, 0, 0);
  lua_getglobal(L, "hop");
  if (lua_istable(L, -1)) {
    lua_pushvalue(L, -2);
    lua_setfield(L, -2, "interrupted_run");
  }
  lua_pop(L, 1);
  throw std::runtime_error("interrupted at hop " + std::to_string(hop) +
                           "; the hops done and the trace are in hop.interrupted_run");
}

}  // namespace hoplab::lua
