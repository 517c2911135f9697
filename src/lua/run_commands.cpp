#include "run_commands.hpp"

#include <cmath>
#include <memory>
#include <stdexcept>

#include "callback.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/core/quantity_rules.hpp"
#include "hoplab/lua/values.hpp"
#include "planner_arg.hpp"

namespace hoplab::lua {
namespace {

// alpha = number, or function(hop, apex) -> number called before each touchdown.
CommandLaw read_command_law(Options& options, const StepCommand& fixed) {
  lua_State* L = options.state();
  int type = options.push("alpha");
  if (type == LUA_TNUMBER) {
    StepCommand command = fixed;
    command.alpha = check_number(L, -1, "alpha");
    lua_pop(L, 1);
    // A fixed alpha out of range is bad input, found before the run starts.
    rules::angle_of_attack().check("alpha", command.alpha);
    return [command](int, const Apex&) { return command; };
  }
  if (type != LUA_TFUNCTION)
    throw InputError("alpha", "a number (rad) or a function(hop, apex) returning one",
                     describe_value(L, -1));
  auto function = std::make_shared<LuaCallback>(L, -1);
  lua_pop(L, 1);
  // Its errors end the run at that hop (CommandFailure), with the hops before it kept.
  return [fixed, function](int hop, const Apex& apex) {
    StepCommand command = fixed;
    try {
      command.alpha = function->call_number(
          [&](lua_State* state) {
            lua_pushinteger(state, hop);
            push_record(state, {{"x", apex.x}, {"y", apex.y}, {"vx", apex.vx}});
            return 2;
          },
          "alpha", "a function returning a number (rad)", "at hop " + std::to_string(hop));
    } catch (const Interrupted&) {
      throw;
    } catch (const std::runtime_error& error) {  // the function raised (not InputError)
      throw CommandFailure(Failure::command_error, error.what());
    }
    return command;
  };
}

}  // namespace

std::vector<Param> run_command_params() {
  return {
      value("alpha", "number (rad) | function(hop, apex)", "the planner's",
            "angle of attack of every hop, or a law called before each touchdown with the hop "
            "number and its start apex {x=, y=, vx=}"),
      number("k", "N/m", "the model's", "leg stiffness of every stance", Rule::positive()),
      number("dE", "J", "0", "energy added at every stance (SLIPic)"),
      value("planner", "hop.Deadbeat", "none", "plan each hop's alpha (or k) dead-beat"),
      value("commands", "list of {hop=, y=, vx= | dE=}", "hold the start apex",
            "the planner's targets from the given hop on"),
  };
}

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
    default_k_ = planner->model().stiffness();
    law_ = planned_command_law(*planner, *commands_, terrain, &plans_, hops, &explained_);
  } else {
    if (options.has("commands"))
      throw InputError("commands", "given with a planner (planner=)", "no planner");
    if (!options.has("alpha")) throw InputError("alpha", "given (or planner=)", "nil");
    StepCommand fixed;
    fixed.k = options.optional_number("k");
    fixed.dE = options.number("dE");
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
    push_plan(L, plans_[index], default_k_);
    lua_setfield(L, -2, "plan");
  } else if (index == plans_.size() && !explained_.constraint.empty()) {
    push_infeasibility(L, explained_);
    lua_setfield(L, -2, "infeasible");
  }
}

}  // namespace hoplab::lua
