#pragma once
// The methods every hopping model shares (hop.slip, hop.slipic, ...), bound once against the
// step interface: step, trajectory, apex_map, fixed_points, periodic_alpha, periodic_k, basin,
// params.
#include <lua.hpp>
#include <memory>

#include "hoplab/lua/binding.hpp"
#include "hoplab/model/step_model.hpp"

namespace hoplab::lua {

// Defines a model class (e.g. "hop.Slip") with the shared methods.
void define_model_class(lua_State* L, const char* class_name, const char* prefix,
                        const FunctionDoc& class_doc);
StepModel& push_model(lua_State* L, std::unique_ptr<StepModel> model, const char* class_name);
// {t=, x=, y=, vx=, vy=, foot_x=, foot_y=}
void push_event(lua_State* L, const EventState& event);
// {ok=true, y=, vx=, x=, stance_time=, ..., touchdown=, liftoff=} or {ok=false, failure=, reason=}
void push_step_result(lua_State* L, const StepResult& result);
// Any model object, or an error "function: parameter must be a hopping model, got ...".
StepModel& check_model(lua_State* L, int index, const char* parameter);

}  // namespace hoplab::lua
