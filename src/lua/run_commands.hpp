#pragma once
// The hop commands of a run (m:trajectory, sim:run): alpha as a number or a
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

// The options a run reads for its commands: alpha, k, dE, planner, commands.
std::vector<Param> run_command_params();

class RunCommands {
 public:
  // Reads alpha/k/dE or planner/commands from `options` for a run of `hops` hops; `terrain` must
  // outlive the run.
  RunCommands(Options& options, const Apex& start, const Terrain& terrain, int hops);
  RunCommands(const RunCommands&) = delete;
  RunCommands& operator=(const RunCommands&) = delete;

  const CommandLaw& law() const { return recorded_; }
  // Sets alpha, dE, k (and plan, or infeasible: the explanation of a hop without a plan) of hop
  // `index` (0-based) on the table on top of the stack.
  void set_hop_fields(lua_State* L, std::size_t index) const;

 private:
  std::optional<CommandSequence> commands_;
  std::vector<Plan> plans_;
  Infeasibility explained_;  // why the planner found no plan for the last hop (if it did not)
  std::vector<StepCommand> used_;
  CommandLaw law_;
  CommandLaw recorded_;   // law_, recording each command in used_
  double default_k_ = 0;  // the model's k, reported when a hop sets none
};

}  // namespace hoplab::lua
