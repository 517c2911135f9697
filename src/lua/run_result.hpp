#pragma once
// The one result shape of a run (m:trajectory, sim:run): a table
//   {ok=, failure=, reason=, hop=, hops={...}, trace=, terrain=, [ode_steps=]}
// where hop is the index of the hop that failed (nil when ok), hops holds every hop attempted
// (the failed one last), trace every row recorded, also when the run stopped early, and
// terrain the ground it ran on (a hop.Terrain, so hop.animate can draw it). The
// table's metatable (hop.Run) prints it as a per-hop summary in the REPL.
#include <cstddef>
#include <functional>
#include <lua.hpp>
#include <memory>
#include <string>
#include <vector>

#include "hoplab/core/terrain.hpp"
#include "hoplab/core/trace.hpp"
#include "hoplab/lua/spec.hpp"
#include "hoplab/model/step_model.hpp"

namespace hoplab::lua {

struct RunOutcome {
  bool ok = true;
  Failure failure = Failure::none;
  std::string reason;
  int failed_hop = 0;  // 1-based; 0 when ok
};

// Pushes the run result; `push_hop(i)` pushes the record of hop i (0-based) as a table.
void push_run_result(lua_State* L, const RunOutcome& outcome, std::size_t hop_count,
                     const std::function<void(std::size_t)>& push_hop, Trace trace,
                     std::shared_ptr<const Terrain> terrain);

// After a run stopped by Ctrl-C (failure interrupted): keeps the run result on top of the stack
// in hop.interrupted_run and throws Interrupted ("interrupted at hop k; ..."), which the binding
// boundary raises as the interrupt error. Does nothing for any other outcome.
void raise_if_interrupted(lua_State* L, const RunOutcome& outcome);

// {ok=true, y=, vx=, x=, E=, stance_time=, ..., touchdown=, liftoff=} or
// {ok=false, failure=, reason=}; E is the energy level of the apex reached (m g y + m vx^2/2).
void push_step_result(lua_State* L, const StepResult& result, double mass, double gravity);

// The fields of a step result and of a run result, for specs.
const std::vector<Field>& step_result_fields();
const std::vector<Field>& run_result_fields();
// For help(): the fields of "hop.Run" or "hop.Step" (a run result's and a step result's
// metatable names), or of the result table at `index`; nullptr for anything else.
const std::vector<Field>* result_fields(const std::string& name);
const std::vector<Field>* result_fields(lua_State* L, int index);

}  // namespace hoplab::lua
