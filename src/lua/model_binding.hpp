#pragma once
// The methods every hopping model shares (hop.slip, hop.slipic, the simulated leg's
// sim:model()), bound once against the step interface: step, trajectory, apex_map,
// fixed_points, periodic_alpha, periodic_k, basin, stability_map, params. A model object keeps
// its default terrain (the constructor's terrain= option), which calls use when they are not
// given one.
#include <lua.hpp>
#include <memory>
#include <vector>

#include "hoplab/lua/binding.hpp"
#include "hoplab/lua/spec.hpp"
#include "hoplab/model/step_model.hpp"

namespace hoplab::lua {

// A model object: the const model, shared with what is made from it (a planner), and the
// workspace of the object's own calls (m:step, m:fixed_points, ...; a study's workers make
// their own). A continuous ODE leg's state between the object's steps lives in `data`.
struct ModelObject {
  std::shared_ptr<const StepModel> model;
  std::unique_ptr<StepData> data;
};

// Defines a model class (e.g. "hop.Slip", errors named "slip:step") with the shared methods.
void define_model_class(lua_State* L, const ClassSpec& spec, const char* prefix);
// Pushes a model object; the value at `terrain_index` (0: none) is its default terrain.
ModelObject& push_model(lua_State* L, std::shared_ptr<const StepModel> model,
                        const char* class_name, int terrain_index = 0);
// Any model object, or an error "parameter must be a hopping model, got ...".
ModelObject& check_model(lua_State* L, int index, const char* parameter);
// Pushes the default terrain of the model at `index` (nil when it has none).
void push_model_terrain(lua_State* L, int index);

}  // namespace hoplab::lua
