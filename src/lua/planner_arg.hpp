#pragma once
// Planner arguments shared by m:trajectory and sim:run: planner = hop.deadbeat{...},
// commands = {{hop=, y=, vx= | dE=}, ...}, and the per-hop plans pushed into a result.
#include <lua.hpp>

#include "hoplab/plan/commands.hpp"
#include "hoplab/plan/deadbeat.hpp"

namespace hoplab::lua {

inline constexpr const char* kDeadbeatClass = "hop.Deadbeat";

DeadbeatPlanner& check_planner(lua_State* L, int index);
// A command list at `index`; nil holds the start apex: {{hop = 1, y = start.y, vx = start.vx}}.
CommandSequence read_commands(lua_State* L, int index, const Apex& start);
// {alpha=, k=, dE=, predicted={y=, vx=, x=}, feasible=, miss=}; k is `default_k` (the model's)
// when the plan leaves it to the model.
void push_plan(lua_State* L, const Plan& plan, double default_k);
// {constraint=, message=, apex_min=, apex_max=, foothold_min=, foothold_max=, blocked={{lo, hi},
// ...}, y_tolerance_needed=, vx_tolerance_needed=, friction_ratio=}; unknown numbers left out.
void push_infeasibility(lua_State* L, const Infeasibility& infeasibility);

}  // namespace hoplab::lua
