// hop.animate: a run drawn as an animated SVG, a self-contained HTML viewer or a GIF
// (view/animation.hpp); hop.view: a map of a sweep whose cells can be hovered and clicked to
// animate a run of each cell (view/map_viewer.hpp). This file only translates Lua values into
// the view layer's plain data.
#include <cmath>
#include <deque>
#include <stdexcept>

#include "bindings.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/binding.hpp"
#include "hoplab/lua/context.hpp"
#include "hoplab/model/trajectory.hpp"
#include "hoplab/view/animation.hpp"
#include "hoplab/view/map_viewer.hpp"
#include "hoplab/view/terrain_profile.hpp"
#include "model_binding.hpp"
#include "terrain_arg.hpp"
#include "trace_lock.hpp"

namespace hoplab::lua {
namespace {

// Run tables are read raw, as option tables are: none of their metamethods runs while C++ holds
// the run's trace.
int raw_field(lua_State* L, int table, const char* key) {
  lua_pushstring(L, key);
  return lua_rawget(L, table);
}

double field_number(lua_State* L, int table, const char* key) {
  double value = raw_field(L, table, key) == LUA_TNUMBER ? lua_tonumber(L, -1) : NAN;
  lua_pop(L, 1);
  return value;
}

std::string field_string(lua_State* L, int table, const char* key) {
  std::string value = raw_field(L, table, key) == LUA_TSTRING ? lua_tostring(L, -1) : "";
  lua_pop(L, 1);
  return value;
}

// ok, failure, reason and hops of a run's result table at `index`.
void read_result(lua_State* L, int index, RunInput& run) {
  index = lua_absindex(L, index);
  if (!lua_istable(L, index)) return;
  raw_field(L, index, "ok");
  run.ok = lua_isnil(L, -1) || lua_toboolean(L, -1);
  lua_pop(L, 1);
  run.failure = field_string(L, index, "failure");
  run.reason = field_string(L, index, "reason");
  if (raw_field(L, index, "hops") == LUA_TTABLE) {
    const auto count = static_cast<lua_Integer>(lua_rawlen(L, -1));
    for (lua_Integer i = 1; i <= count; ++i) {
      lua_rawgeti(L, -1, i);
      const int hop = lua_gettop(L);
      HopSummary s;
      if (lua_istable(L, hop)) {
        s.alpha = field_number(L, hop, "alpha");
        s.dE = field_number(L, hop, "dE");
        s.apex_x = field_number(L, hop, "x");
        s.apex_y = field_number(L, hop, "y");
        s.apex_vx = field_number(L, hop, "vx");
        raw_field(L, hop, "ok");
        s.ok = lua_isnil(L, -1) || lua_toboolean(L, -1);
        lua_pop(L, 1);
        s.failure = field_string(L, hop, "failure");
      }
      run.hops.push_back(s);
      lua_pop(L, 1);
    }
  }
  lua_pop(L, 1);
}

// A run: a run result (a table with .trace, .hops, .ok, .terrain: m:trajectory, sim:run) or a
// trace with its result table (`result`, 0: none). Pushes the trace, so that it stays
// referenced while the caller keeps it there, whatever a callback does to the run table.
RunInput read_run(lua_State* L, int value, int result, const std::string& parameter) {
  value = lua_absindex(L, value);
  RunInput run;
  if (Trace* trace = test_object<Trace>(L, value)) {
    run.trace = trace;
    if (result) read_result(L, result, run);
    lua_pushvalue(L, value);
    return run;
  }
  if (lua_istable(L, value)) {
    raw_field(L, value, "trace");
    if (Trace* trace = test_object<Trace>(L, -1)) {
      run.trace = trace;
      read_result(L, value, run);
      return run;
    }
    lua_pop(L, 1);
  }
  throw InputError(parameter, "a run (m:trajectory{...} or sim:run{...}), or a trace with result=",
                   describe_value(L, value));
}

// The terrain of the drawing: terrain= when given, else the run's own (run results keep it).
std::shared_ptr<const Terrain> run_ground(Options& options, int run_value) {
  lua_State* L = options.state();
  if (lua_istable(L, run_value)) {
    raw_field(L, run_value, "terrain");
    auto terrain = read_terrain_option(options, lua_gettop(L));
    lua_pop(L, 1);
    return terrain;
  }
  return read_terrain_option(options);
}

AnimationOptions read_animation_options(Options& options) {
  AnimationOptions o;
  o.speed = options.number("speed");
  o.fps = options.number("fps");
  o.width = options.integer("width");
  o.height = options.integer("height");
  return o;
}

// `out` through the run context (relative paths land under --out DIR), its folders created.
std::string output_path(lua_State* L, const std::string& out) {
  try {
    return run_context(L).output_path(out);
  } catch (const std::runtime_error& e) {
    // Free-form, so the system's reason is not cut like a long value.
    throw InputError("out must be a path whose folders can be made, got \"" + out + "\" (" +
                     e.what() + ")");
  }
}

std::vector<ViewPoint> run_terrain(const Terrain& terrain, const Trace& trace) {
  const auto [x_min, x_max] = run_x_range(trace);
  return terrain_profile(terrain, x_min, x_max);
}

const FunctionSpec& animate_spec() {
  static const FunctionSpec spec{
      "hop.animate",
      "draw a run: the leg (or the point mass on its spring), the CoG path, the SLIPic ghost, "
      "the terrain and per-hop labels; .html is an interactive viewer with play/pause, a time "
      "slider, hop buttons and linked plots",
      {value("run", "run result | hop.Trace", Param::kRequired,
             "m:trajectory{...} or sim:run{...} (or a trace with result=)"),
       value("result", "run result", "none", "the result of a trace given as run="),
       value("leg", "hop.Leg", "the trace's", "the leg drawn (a sim trace names its own)"),
       terrain_param("the run's", "the ground drawn"),
       text("out", Param::kRequired, "the file: .html, .svg, .gif or .mp4"),
       number("speed", "", "1", "run seconds per second shown (1: real time)",
              Rule::open_closed(0, 100)),
       number("fps", "1/s", "30", "frames per second (SVG, GIF and MP4)", Rule::closed(1, 100)),
       integer("width", "960", "pixels", Rule::whole(100, 10000)),
       integer("height", "420", "pixels", Rule::whole(100, 10000)),
       text("title", "none", "the title shown")},
      CallShape::options,
      "the path written",
      nullptr,
      nullptr,
      "run = hop.slip{}:trajectory{y = 0.5, vx = 2.5, alpha = hop.deg(24.3), steps = 3}\n"
      "hop.animate{run = run, out = \"run.html\"}"};
  return spec;
}

int animate(lua_State* L) {
  Options options(L, 1, animate_spec());
  options.push("run");
  if (lua_isnil(L, -1)) throw InputError("run", "a run (m:trajectory{...}, sim:run{...})", "nil");
  const int run_value = lua_gettop(L);
  const int result = options.push("result") == LUA_TNIL ? 0 : lua_gettop(L);
  RunInput run = read_run(L, run_value, result, "run");  // its trace stays on the stack
  const TraceLock lock(L, *run.trace);  // the terrain function runs while it is read
  if (options.push("leg") != LUA_TNIL) run.leg = check_leg(L, -1, "leg");
  lua_pop(L, 1);
  auto terrain = run_ground(options, run_value);
  const std::string out = options.string("out").value_or("");
  if (out.empty()) throw InputError("out", "a file name (.html, .svg, .gif or .mp4)", "nil");
  run.title = options.string("title").value_or("");
  const AnimationOptions animation = read_animation_options(options);
  options.finish();
  animation_format(out);  // a bad extension fails before any folder is made
  validate(animation);
  if (run.trace->row_count() == 0)
    throw InputError("run.trace", "a trace with at least one row", "0 rows");
  run.terrain = run_terrain(*terrain, *run.trace);
  const std::string path = output_path(L, out);
  if (run_context(L).writes_files) {
    write_animation(run, animation, path);
    run_context(L).written.push_back(path);
  }
  lua_pushstring(L, path.c_str());
  return 1;
}

// The row of a trace as a table {column = value, ...}.
void push_row(lua_State* L, const Trace& trace, std::size_t row) {
  lua_createtable(L, 0, static_cast<int>(trace.column_count()));
  for (std::size_t c = 0; c < trace.column_count(); ++c) {
    lua_pushnumber(L, trace.column(c)[row]);
    lua_setfield(L, -2, trace.names()[c].c_str());
  }
}

// What computes a cell's run: a Lua function(row) or a model stepped from the row's fixed point.
struct CellRuns {
  int function = 0;  // stack index of run=
  ModelObject* model = nullptr;
  int steps = 3;
  double dt = 1e-3;
  std::shared_ptr<const Terrain> terrain;
  int anchor = 0;                        // a Lua table keeping the returned runs' traces alive
  std::vector<TraceLock> locks;          // and locking them
  std::deque<TrajectoryResult> results;  // model runs (stable addresses)
};

std::optional<RunInput> function_run(lua_State* L, CellRuns& cells, const Trace& trace,
                                     std::size_t row) {
  const int top = lua_gettop(L);
  lua_pushvalue(L, cells.function);
  push_row(L, trace, row);
  lua_call(L, 1, 2);
  if (lua_isnil(L, top + 1)) {
    lua_settop(L, top);
    return std::nullopt;
  }
  RunInput run = read_run(L, top + 1, lua_istable(L, top + 2) ? top + 2 : 0, "run(row)");
  lua_rawseti(L, cells.anchor, static_cast<lua_Integer>(lua_rawlen(L, cells.anchor)) + 1);
  cells.locks.emplace_back(L, *run.trace);  // the later cells' run= runs while it is held
  lua_settop(L, top);
  return run;
}

// The model's trajectory from the row's apex (y, vx) at its alpha (and k): the fixed point's
// hop sequence for a sweep row. Rows without a finite apex have no run.
std::optional<RunInput> model_run(CellRuns& cells, const Trace& trace, std::size_t row) {
  auto value = [&](const char* name) {
    auto index = trace.find(name);
    return index ? trace.column(*index)[row] : NAN;
  };
  for (const char* name : {"y", "vx", "alpha"})
    if (!trace.find(name))
      throw InputError("model", "a trace with columns y, vx and alpha to run from",
                       "no " + std::string(name));
  const double y = value("y"), vx = value("vx"), alpha = value("alpha"), k = value("k");
  if (!std::isfinite(y) || !std::isfinite(vx) || !std::isfinite(alpha)) return std::nullopt;
  StepCommand command;
  command.alpha = alpha;
  if (std::isfinite(k)) command.k = k;
  cells.results.push_back(run_trajectory(
      *cells.model->model, *cells.model->data, Apex{0, y, vx},
      [command](int, const Apex&) { return command; }, cells.steps, *cells.terrain, cells.dt));
  const TrajectoryResult& result = cells.results.back();
  // Ctrl-C during a cell's run stops the view (it said "run.trace must be a trace with at least
  // one row" and exited 1, issue 27).
  if (result.failure == Failure::interrupted) throw Interrupted();
  RunInput run;
  run.trace = &result.trace;
  run.ok = result.ok;
  run.failure = result.ok ? "" : failure_name(result.failure);
  run.reason = result.detail;
  for (const StepResult& step : result.steps)
    run.hops.push_back({alpha, 0.0, step.apex.x, step.apex.y, step.apex.vx, step.ok,
                        step.ok ? "" : failure_name(step.failure)});
  return run;
}

void read_cell_runs(Options& options, CellRuns& cells) {
  lua_State* L = options.state();
  const int type = options.push("run");
  if (type == LUA_TFUNCTION)
    cells.function = lua_gettop(L);
  else if (type != LUA_TNIL)
    throw InputError("run", "a function(row) returning the cell's run", describe_value(L, -1));
  int model = 0;
  if (options.push("model") != LUA_TNIL) {
    cells.model = &check_model(L, -1, "model");
    model = lua_gettop(L);
  }
  if (cells.function && cells.model)
    throw InputError("model", "not given together with run=", "both");
  cells.steps = options.integer("steps");
  cells.dt = options.number("dt");
  if (model) push_model_terrain(L, model);
  cells.terrain = read_terrain_option(options, model ? lua_gettop(L) : 0);
  lua_newtable(L);
  cells.anchor = lua_gettop(L);
}

// One run per cell with rows, from run= or model=; none without either.
std::vector<std::optional<RunInput>> compute_cell_runs(lua_State* L, CellRuns& cells,
                                                       const Trace& trace, const MapGrid& grid,
                                                       double max_runs) {
  std::vector<std::optional<RunInput>> runs;
  if (!cells.function && !cells.model) return runs;
  std::size_t filled = 0;
  for (const MapCell& cell : grid.cells) filled += cell.representative ? 1 : 0;
  if (static_cast<double>(filled) > max_runs)
    throw InputError("max_runs",
                     ">= the " + std::to_string(filled) +
                         " cells with rows, one run each (or give no run=/model=)",
                     format_number(max_runs));
  for (const MapCell& cell : grid.cells) {
    std::optional<RunInput> run;
    if (cell.representative)
      run = cells.function ? function_run(L, cells, trace, *cell.representative)
                           : model_run(cells, trace, *cell.representative);
    if (run) run->terrain = run_terrain(*cells.terrain, *run->trace);
    runs.push_back(std::move(run));
  }
  return runs;
}

const FunctionSpec& view_spec() {
  static const FunctionSpec spec{
      "hop.view",
      "a map of a trace's grid (a sweep, a viability map): hover a cell for its rows, click it "
      "to animate its run",
      {value("trace", "hop.Trace", Param::kRequired, "the grid's rows (hop.sweep, ...)"),
       text("x", Param::kRequired, "the column across"),
       text("y", Param::kRequired, "the column up"),
       text("color", Param::kRequired, "the column that colours each cell"),
       text("out", Param::kRequired, "the file (.html)"),
       value("run", "function(row)", "none", "returns the run of the cell whose row it is given"),
       value("model", "hopping model", "none",
             "or: run each cell from its row's apex (y, vx) at its alpha (and k)"),
       integer("steps", "3", "hops of a model= run", Rule::whole(1, 20)),
       number("dt", "s", "0.001", "row spacing of a model= run", Rule::closed(1e-4, 0.05)),
       terrain_param("the model's", "the ground of the runs"),
       number("max_runs", "", "400", "largest number of cell runs computed", Rule::nonnegative()),
       text("title", "none", "the title shown"),
       integer("width", "760", "pixels of the map", Rule::whole(100, 10000)),
       integer("height", "520", "pixels of the map", Rule::whole(100, 10000)),
       number("speed", "", "1", "speed of the cell runs' animation", Rule::open_closed(0, 100))},
      CallShape::options,
      "the path written"};
  return spec;
}

int view(lua_State* L) {
  Options options(L, 1, view_spec());
  options.push("trace");
  if (lua_isnil(L, -1)) throw InputError("trace", "a trace (hop.sweep, ...)", "nil");
  MapInput input;
  input.trace = &check_trace(L, -1, "trace");
  const TraceLock lock(L, *input.trace);  // run= and the runs' terrain functions run meanwhile
  const std::string out = options.string("out").value_or("");
  if (out.empty()) throw InputError("out", "a file name (.html)", "nil");
  for (auto [key, target] :
       {std::pair{"x", &input.x}, std::pair{"y", &input.y}, std::pair{"color", &input.color}}) {
    std::optional<std::string> name = options.string(key);
    if (!name) throw InputError(key, "a column name", "nil");
    *target = *name;
  }
  input.title = options.string("title").value_or("");
  MapOptions map;
  map.width = options.integer("width");
  map.height = options.integer("height");
  map.run = AnimationOptions{options.number("speed"), 30.0, 720, 300};
  const double max_runs = options.number("max_runs");
  CellRuns cells;
  read_cell_runs(options, cells);
  options.finish();
  check_map_extension(out);  // before any folder is made
  validate(map.run);
  const MapGrid grid = map_grid(*input.trace, input.x, input.y, input.color);
  const std::string path = output_path(L, out);
  if (run_context(L).writes_files) {  // the cell runs are computed where the page is written
    input.runs = compute_cell_runs(L, cells, *input.trace, grid, max_runs);
    write_map_viewer(input, map, path);
    run_context(L).written.push_back(path);
  }
  lua_pushstring(L, path.c_str());
  return 1;
}

}  // namespace

void open_animate(lua_State* L, int hop) {
  set_function(L, hop, "animate", protected_function<animate>, animate_spec());
  set_function(L, hop, "view", protected_function<view>, view_spec());
}

}  // namespace hoplab::lua
