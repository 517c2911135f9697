#pragma once
// One binding file per object family; each adds its functions to the `hop` table at `hop`.
#include <lua.hpp>

#include "hoplab/core/trace.hpp"
#include "hoplab/leg/params.hpp"

namespace hoplab::lua {

void open_hop_basics(lua_State* L, int hop);     // hop.deg, hop.todeg, hop.version, help
void open_trace(lua_State* L, int hop);          // hop.trace and the Trace class
void open_leg(lua_State* L, int hop);            // hop.leg and the Leg class
void open_slip(lua_State* L, int hop);           // hop.slip (model methods: model_binding.hpp)
void open_slipic(lua_State* L, int hop);         // hop.slipic
void open_range(lua_State* L, int hop);          // hop.range
void open_sweep(lua_State* L, int hop);          // hop.sweep
void open_map(lua_State* L, int hop);            // hop.map, hop.mpi
void open_periodic_scan(lua_State* L, int hop);  // hop.periodic_scan
void open_viability(lua_State* L, int hop);      // hop.viability
void open_plot(lua_State* L, int hop);           // hop.plot
void open_terrain(lua_State* L, int hop);        // hop.terrain.* and the Terrain class
void open_deadbeat(lua_State* L, int hop);       // hop.deadbeat and the planner class
void open_legsim(lua_State* L, int hop);         // hop.legsim, hop.knee_torque
void open_animate(lua_State* L, int hop);        // hop.animate, hop.view
void open_fit(lua_State* L, int hop);            // hop.fit_leg, leg_readouts, leg_targets, ...
void open_speeds(lua_State* L, int hop);         // hop.largest_stable_speed

// Pushes the hop table (kept by the runtime, whatever the script does to the global `hop`).
void push_hop_table(lua_State* L);

// Pushes a Trace object made by C++ (e.g. a model's trajectory).
Trace& push_trace(lua_State* L, Trace trace);
Trace& check_trace(lua_State* L, int index, const char* parameter);

LegParams& push_leg(lua_State* L, const LegParams& params);
const LegParams& check_leg(lua_State* L, int index, const char* parameter = "self");

inline constexpr const char* kTraceClass = "hop.Trace";
inline constexpr const char* kLegClass = "hop.Leg";

}  // namespace hoplab::lua
