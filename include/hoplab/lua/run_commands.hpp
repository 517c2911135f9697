#pragma once
// The hop commands of a run (model:trajectory, sim:run): alpha as a number or a
// function(hop, apex), with optional k and dE; or planner = hop.deadbeat{...} with its
// commands = {{hop=, y=, vx= | dE=}, ...}. Records each hop's command and plan for the result.
#include <lua.hpp>
#include <optional>
#include <vector>

#include "hoplab/lua/args.hpp"
#include "hoplab/model/trajectory.hpp"
#include "hoplab/plan/commands.hpp"
#include "hoplab/plan/deadbeat.hpp"

namespace hoplab::lua {

class RunCommands {
 public:
  // Reads alpha/k/dE or planner/commands from `options` for a run of `hops` hops; `terrain` must
  // outlive the run.
  RunCommands(Options& options, const Apex& start, const Terrain& terrain, int hops);
  RunCommands(const RunCommands&) = delete;
  RunCommands& operator=(const RunCommands&) = delete;

  const CommandLaw& law() const { return recorded_; }
  // Sets alpha, dE (and k, plan) of hop `index` (0-based) on the table on top of the stack.
  void set_hop_fields(lua_State* L, std::size_t index) const;

 private:
  std::optional<CommandSequence> commands_;
  std::vector<Plan> plans_;
  std::vector<StepCommand> used_;
  CommandLaw law_;
  CommandLaw recorded_;  // law_, recording each command in used_
};

// {ok=} and, when not ok, failure=, reason= and hop= (the hop that failed), as a new table on
// the stack.
void push_run_outcome(lua_State* L, bool ok, Failure failure, const std::string& detail, int hop);

// After a run stopped by Ctrl-C: keeps the result table on top of the stack in
// hop.interrupted_run and raises "interrupted at hop k" (as the interrupt hook would, once).
// Does nothing for any other outcome.
void raise_if_interrupted(lua_State* L, Failure failure, int hop);

}  // namespace hoplab::lua
