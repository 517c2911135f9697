#include "study_call.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "bindings.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/core/units.hpp"
#include "hoplab/engine/mpi.hpp"
#include "hoplab/lua/binding.hpp"
#include "hoplab/lua/context.hpp"
#include "hoplab/lua/values.hpp"

namespace hoplab::lua {
namespace {

constexpr const char* kEngineOptions[] = {"workers", "progress", "checkpoint", "on_error",
                                          "resume"};

std::string read_checkpoint(Options& options) {
  std::optional<std::string> given = options.string("checkpoint");
  if (!given) return "";
  if (given->empty()) throw InputError("checkpoint", "a file name", "\"\"");
  return run_context(options.state()).output_path(*given, false, "checkpoint");
}

// The call's inputs for the trace's sidecar: the engine options do not change the result.
nlohmann::json result_inputs(const Options& options) {
  nlohmann::json inputs = options.inputs();
  for (const char* key : kEngineOptions) inputs.erase(key);
  return inputs;
}

void push_failures(lua_State* L, const Study& study, const StudyResult& result) {
  lua_createtable(L, static_cast<int>(result.cells_failed), 0);
  lua_Integer n = 0;
  for (std::size_t i = 0; i < result.cells.size(); ++i) {
    if (result.cells[i].status != CellStatus::failed) continue;
    lua_createtable(L, 0, 2 + static_cast<int>(study.key_columns.size()));
    set_integer(L, "cell", static_cast<long long>(i + 1));
    if (study.key) {
      const std::vector<double> key = study.key(i);
      for (std::size_t c = 0; c < key.size() && c < study.key_columns.size(); ++c) {
        const std::string& name = study.key_columns[c];
        if (is_count_column(name) && key[c] == std::floor(key[c]) && std::abs(key[c]) < 1e15)
          set_integer(L, name.c_str(), static_cast<long long>(key[c]));
        else
          set_number(L, name.c_str(), key[c]);
      }
    }
    set_string(L, "message", result.cells[i].message);
    lua_rawseti(L, -2, ++n);
  }
}

// Keeps the finished cells in hop.interrupted_study and raises.
[[noreturn]] void raise_unfinished(lua_State* L, const Study& study, const StudyResult& result,
                                   Trace trace) {
  push_hop_table(L);
  push_trace(L, std::move(trace));
  lua_setfield(L, -2, "interrupted_study");
  lua_pop(L, 1);
  const std::string total = std::to_string(result.cells.size());
  if (result.end == StudyEnd::interrupted)
    throw Interrupted("interrupted after " + std::to_string(result.cells_done) + " of " + total +
                      " cells; their rows are in hop.interrupted_study");
  std::string what = result.message;
  if (result.failed_cell != StudyResult::kNoCell)
    what = describe_cell(study, result.failed_cell) + " failed: " + what;
  const std::size_t finished = result.cells_done - result.cells_failed;
  const std::string hint = result.failed_cell == StudyResult::kNoCell
                               ? ""
                               : "; on_error = \"record\" records a failed cell and goes on";
  throw std::runtime_error(what + " (the rows of the " + std::to_string(finished) + " of " + total +
                           " cells that finished are in hop.interrupted_study" + hint + ")");
}

void report_checkpoint(lua_State* L, const StudyCall& call, const StudyResult& result) {
  if (mpi::rank() != 0 || call.engine.checkpoint.empty()) return;
  const std::string name = current_function_name(L);
  if (!result.checkpoint_note.empty())
    std::fprintf(stderr, "%s: %s\n", name.c_str(), result.checkpoint_note.c_str());
  if (result.cells_resumed > 0)
    std::fprintf(stderr, "%s: %zu of %zu cells read from the checkpoint %s\n", name.c_str(),
                 result.cells_resumed, result.cells.size(), call.engine.checkpoint.c_str());
}

}  // namespace

ProgressBar::Mode read_progress(Options& options) {
  lua_State* L = options.state();
  const int type = options.push("progress");
  ProgressBar::Mode mode = ProgressBar::Mode::automatic;
  if (type == LUA_TBOOLEAN)
    mode = lua_toboolean(L, -1) ? ProgressBar::Mode::always : ProgressBar::Mode::never;
  else if (type != LUA_TNIL)
    throw InputError("progress", "true or false", describe_value(L, -1));
  lua_pop(L, 1);
  // Batch mode (hoplab run, which sets an output folder) draws no bar unless asked; under MPI
  // only rank 0 draws it.
  if (mode == ProgressBar::Mode::automatic && !run_context(L).out_dir.empty())
    mode = ProgressBar::Mode::never;
  if (mpi::rank() != 0) mode = ProgressBar::Mode::never;
  return mode;
}

std::vector<Param> study_params(bool with_workers) {
  std::vector<Param> params;
  if (with_workers) {
    params.push_back(integer("workers", "the cores (shared among the MPI ranks of a machine)",
                             "worker threads in this process", Rule::whole(1, 1024)));
    params.push_back(integer("threads", "= workers",
                             "the same as workers, 0 for every core (the name of earlier versions)",
                             Rule::whole(0, 1024)));
  }
  params.push_back(value("progress", "boolean", "on a terminal, after 1 s",
                         "draw a progress bar on stderr (batch mode: only when true)"));
  params.push_back(
      text("checkpoint", "none",
           "journal of finished cells: a rerun computes only the others; it records what the "
           "cells depend on (grid, models, terrain, and the code, upvalues and globals of Lua "
           "functions) and refuses a rerun of another study, naming the difference"));
  params.push_back(choice(
      "resume", "verify", {"verify", "trust"},
      "a checkpoint whose study hoplab cannot compare whole (a C function it does not know, a "
      "userdata that is no hoplab object): refused (verify), or resumed all the same (trust, "
      "which the sidecar records as resume and resumed_unverified)"));
  params.push_back(choice("on_error", "stop", {"stop", "record"},
                          "a cell that raises: stop the study, or record it as failed and go on"));
  return params;
}

const std::vector<Field>& study_failure_fields() {
  static const std::vector<Field> fields = {
      {"cell", "", "the failed cell's number, in cell order"},
      {"[key columns]", "", "the values that name the cell (knee, alpha, k, E; job)"},
      {"message", "", "what the cell raised"},
  };
  return fields;
}

StudyCall read_study_call(Options& options, bool with_workers) {
  StudyCall call;
  if (with_workers) {
    const std::optional<int> workers = options.optional_integer("workers");
    const std::optional<int> threads = options.optional_integer("threads");
    if (workers && threads)
      throw InputError("threads", "left out when workers is given (the same option)",
                       std::to_string(*threads));
    call.engine.workers = workers ? *workers : threads.value_or(0);
  }
  call.progress = read_progress(options);
  call.engine.checkpoint = read_checkpoint(options);
  call.engine.on_error = options.choice("on_error") == "record" ? OnError::record : OnError::stop;
  call.engine.trust_checkpoint = options.choice("resume") == "trust";
  return call;
}

nlohmann::json call_record(lua_State* L, const Options& options) {
  return {{"function", current_function_name(L)}, {"inputs", result_inputs(options)}};
}

StudyResult run_complete_study(lua_State* L, const Options& options, const Study& study,
                               StudyCall call,
                               const std::function<Trace(const StudyResult&)>& make_trace) {
  options.inputs();  // read before any cell's Lua code can change the options table
  StudyResult result;
  {
    ProgressBar bar(current_function_name(L), call.progress);
    call.engine.progress = [&bar](std::size_t done, std::size_t total) { bar.update(done, total); };
    result = run_study(study, call.engine);
  }
  report_checkpoint(L, call, result);
  if (result.end != StudyEnd::complete) {
    Trace trace = make_trace(result);
    trace.metadata()["call"] = call_record(L, options);
    raise_unfinished(L, study, result, std::move(trace));
  }
  return result;
}

void push_study_failures(lua_State* L, const Study& study, const StudyResult& result) {
  push_failures(L, study, result);
}

int run_study_call(lua_State* L, Options& options, const Study& study, StudyCall call,
                   const std::function<Trace(const StudyResult&)>& make_trace) {
  const StudyResult result = run_complete_study(L, options, study, std::move(call), make_trace);
  Trace trace = make_trace(result);
  trace.metadata()["call"] = call_record(L, options);
  push_trace(L, std::move(trace));
  push_failures(L, study, result);
  return 2;
}

}  // namespace hoplab::lua
