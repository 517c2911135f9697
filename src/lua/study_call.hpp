#pragma once
// What every function driven by the cell engine (engine/cell_engine.hpp) shares: its options
// (workers, progress, checkpoint, on_error) and how its study runs and ends, the same for
// hop.sweep, m:stability_map and hop.map:
// - a progress bar labelled with the function's name (rank 0 only under MPI);
// - a relative checkpoint path lands under --out in batch mode (its folder is not made);
// - at Ctrl-C, or when a cell fails under on_error = "stop", the finished cells' trace goes to
//   hop.interrupted_study and the call raises ("interrupted after N of M cells; ...", or the
//   failing cell and its message);
// - otherwise the call returns the trace and the list of failed cells
//   ({cell =, <key columns> =, message =}, empty unless on_error = "record" met failures).
#include <functional>
#include <lua.hpp>
#include <vector>

#include "hoplab/engine/cell_engine.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/spec.hpp"
#include "hoplab/view/progress_bar.hpp"

namespace hoplab::lua {

// The engine options as spec parameters; without `workers` for studies that run on the calling
// thread (a Lua function computes each cell).
std::vector<Param> study_params(bool with_workers = true);
// The fields of the failures list a study call returns second.
const std::vector<Field>& study_failure_fields();

// progress = true | false | nil: always, never, or on a terminal outside batch mode; never on
// an MPI rank other than 0. InputError for anything else.
ProgressBar::Mode read_progress(Options& options);

struct StudyCall {
  EngineOptions engine;
  ProgressBar::Mode progress = ProgressBar::Mode::automatic;
};
StudyCall read_study_call(Options& options, bool with_workers = true);

// Runs `study` with the call's progress bar and reports its checkpoint; when it did not complete,
// raises as above (the trace `make_trace` makes of the finished cells in hop.interrupted_study).
// For calls that return more than a trace (hop.viability).
StudyResult run_complete_study(lua_State* L, const Options& options, const Study& study,
                               StudyCall call,
                               const std::function<Trace(const StudyResult&)>& make_trace);
// Pushes the list of failed cells ({cell =, <key columns> =, message =}).
void push_study_failures(lua_State* L, const Study& study, const StudyResult& result);
// {function =, inputs =} of the running call for a trace's metadata, the engine options left out.
nlohmann::json call_record(lua_State* L, const Options& options);

// Runs `study`, then pushes its trace (made by `make_trace`, with the call's inputs in its
// metadata, the engine options left out) and the failures list, and returns 2; or raises as
// above. Call after options.finish().
int run_study_call(lua_State* L, Options& options, const Study& study, StudyCall call,
                   const std::function<Trace(const StudyResult&)>& make_trace);

}  // namespace hoplab::lua
