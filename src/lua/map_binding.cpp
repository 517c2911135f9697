// hop.map: a batch of independent jobs (terrain seeds, run settings) through the cell engine,
// each computed by a Lua function into rows of named numbers. Lua runs on the calling thread
// only, so the jobs of one process run one after the other; under mpirun they are spread over
// the ranks. hop.mpi: this process's MPI rank and the number of ranks.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bindings.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/engine/cell_engine.hpp"
#include "hoplab/engine/mpi.hpp"
#include "hoplab/lua/args.hpp"
#include "hoplab/lua/binding.hpp"
#include "hoplab/lua/values.hpp"
#include "interrupt_hook.hpp"
#include "study_call.hpp"
#include "value_identity.hpp"

namespace hoplab::lua {
namespace {

constexpr double kMaxJobs = 1e7;

const std::vector<Field>& map_columns() {
  static const std::vector<Field> columns = {
      {"job", "", "the job's number (1-based)"},
      {"<fn's names>", "as named", "what fn returned; NaN where a row has no such name"},
  };
  return columns;
}

const FunctionSpec& map_spec() {
  static const std::vector<Param> params = [] {
    std::vector<Param> p = {
        value("jobs", "list", "none (give jobs or n)", "the jobs; fn(jobs[i], i) computes job i"),
        integer("n", "none (give jobs or n)", "jobs 1..n; fn(i, i) computes job i",
                Rule::whole(1, kMaxJobs)),
        value("fn", "function(job, i)", Param::kRequired,
              "returns a row {name = number | boolean, ...}, a list of rows, or nil (no rows)"),
        strings("columns", "every name fn returns, sorted", "the value columns, in this order"),
        value("identity", "any value", "none",
              "what fn depends on beyond jobs, its code, the values it closes over and the globals "
              "it reads, which a checkpoint records already")};
    for (Param& engine : study_params(false)) p.push_back(engine);
    return p;
  }();
  static const FunctionSpec spec{
      "hop.map",
      "run fn on every job through the cell engine: one row or more per job, in job order, the "
      "same for any number of MPI ranks; progress, Ctrl-C, checkpoints and on_error as "
      "hop.sweep (fn runs on the calling thread of each process)",
      params,
      CallShape::options,
      "a hop.Trace (job, then fn's names), and the list of failed jobs",
      &study_failure_fields(),
      &map_columns(),
      "tr = hop.map{n = 4, fn = function(i)\n"
      "  local r = hop.slip{}:step{y = 0.5, vx = 2.5, alpha = hop.deg(22 + i)}\n"
      "  return {ok = r.ok, y = r.ok and r.y or 0 / 0}\nend}\ntr:csv(\"steps.csv\")"};
  return spec;
}

// The names of the value columns a map's rows may use, fixed (`columns =`) or open.
struct MapColumns {
  std::vector<std::string> fixed;
};

// One row {name = number | boolean}: its names and values, sorted by name (Lua's table order is
// not the same from run to run).
std::vector<std::pair<std::string, double>> read_row(lua_State* L, int index,
                                                     const std::string& where) {
  std::vector<std::pair<std::string, double>> row;
  lua_pushnil(L);
  while (lua_next(L, index)) {
    if (lua_type(L, -2) != LUA_TSTRING)
      throw InputError(where, "keyed by column names", "a key " + describe_value(L, -2));
    const std::string name = lua_tostring(L, -2);
    if (name == "job")
      throw InputError(where + ".job", "left out (hop.map writes the job number itself)",
                       describe_value(L, -1));
    double value;
    if (lua_type(L, -1) == LUA_TNUMBER)
      value = lua_tonumber(L, -1);
    else if (lua_type(L, -1) == LUA_TBOOLEAN)
      value = lua_toboolean(L, -1) ? 1.0 : 0.0;
    else
      throw InputError(where + "." + name, "a number or a boolean", describe_value(L, -1));
    row.emplace_back(name, value);
    lua_pop(L, 1);
  }
  std::sort(row.begin(), row.end());
  return row;
}

// fn's result at `index` as the cell's rows.
CellRows read_rows(lua_State* L, int index, const MapColumns& columns) {
  index = lua_absindex(L, index);
  std::vector<std::vector<std::pair<std::string, double>>> rows;
  if (lua_isnil(L, index)) return {};
  if (!lua_istable(L, index))
    throw InputError("fn's result", "a row {name = number, ...}, a list of rows, or nil",
                     describe_value(L, index));
  const lua_Integer listed = static_cast<lua_Integer>(lua_rawlen(L, index));
  for (lua_Integer i = 1; i <= listed; ++i) {
    lua_rawgeti(L, index, i);
    const std::string where = "fn's result[" + std::to_string(i) + "]";
    if (!lua_istable(L, -1))
      throw InputError(where, "a row {name = number, ...}", describe_value(L, -1));
    rows.push_back(read_row(L, lua_gettop(L), where));
    lua_pop(L, 1);
  }
  if (listed == 0) rows.push_back(read_row(L, index, "fn's result"));
  CellRows out;
  if (columns.fixed.empty()) {
    for (const auto& row : rows)
      for (const auto& entry : row)
        if (std::find(out.columns.begin(), out.columns.end(), entry.first) == out.columns.end())
          out.columns.push_back(entry.first);
  }
  const std::vector<std::string>& names = columns.fixed.empty() ? out.columns : columns.fixed;
  for (const auto& row : rows) {
    std::vector<double> values(names.size(), NAN);
    for (const auto& [name, value] : row) {
      auto at = std::find(names.begin(), names.end(), name);
      if (at == names.end())
        throw InputError("fn's result." + name, "one of the columns given", "a name not in them");
      values[static_cast<std::size_t>(at - names.begin())] = value;
    }
    out.values.insert(out.values.end(), values.begin(), values.end());
  }
  if (rows.size() == 1 && rows.front().empty()) out.values.clear();  // {}: no row
  return out;
}

// Pushes a copy of the first `count` entries of the list at `index`: fn gets the jobs as given
// even when it changes the list.
int copy_jobs(lua_State* L, int index, std::size_t count) {
  lua_createtable(L, static_cast<int>(count), 0);
  for (std::size_t i = 1; i <= count; ++i) {
    lua_rawgeti(L, index, static_cast<lua_Integer>(i));
    lua_rawseti(L, -2, static_cast<lua_Integer>(i));
  }
  return lua_gettop(L);
}

class MapWorker final : public CellWorker {
 public:
  // `fn` and `jobs` (0: jobs are 1..n) are stack indices of the hop.map call, which runs the
  // whole study on its own thread.
  MapWorker(int fn, int jobs, const MapColumns& columns)
      : fn_(fn), jobs_(jobs), columns_(columns) {}

  CellRows compute(std::size_t index) override {
    lua_State* L = calling_state();
    if (!L) throw std::logic_error("hoplab: hop.map's fn called from a worker thread");
    luaL_checkstack(L, 8, "hop.map");
    const int top = lua_gettop(L);
    lua_pushvalue(L, fn_);
    const lua_Integer number = static_cast<lua_Integer>(index) + 1;
    if (jobs_)
      lua_rawgeti(L, jobs_, number);
    else
      lua_pushinteger(L, number);
    lua_pushinteger(L, number);
    if (lua_pcall(L, 2, 1, 0) != LUA_OK) {
      const bool interrupted = is_interrupt_error(L, -1);
      const std::string message =
          lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : describe_value(L, -1);
      lua_settop(L, top);
      if (interrupted) throw Interrupted();
      throw std::runtime_error(message);
    }
    try {
      CellRows rows = read_rows(L, -1, columns_);
      lua_settop(L, top);
      return rows;
    } catch (...) {
      lua_settop(L, top);
      throw;
    }
  }

 private:
  int fn_, jobs_;
  const MapColumns& columns_;
};

int map(lua_State* L) {
  Options options(L, 1, map_spec());
  const int given = options.push("jobs") == LUA_TNIL ? 0 : lua_gettop(L);
  const std::optional<int> n = options.optional_integer("n");
  if (given && !lua_istable(L, given)) throw InputError("jobs", "a list", describe_value(L, given));
  if (given && n) throw InputError("jobs", "given without n (jobs or n, not both)", "both");
  if (!given && !n) throw InputError("jobs or n", "given", "neither");
  const std::size_t count = given ? lua_rawlen(L, given) : static_cast<std::size_t>(*n);
  if (count == 0) throw InputError("jobs", "a non-empty list", "an empty one");
  if (static_cast<double>(count) > kMaxJobs)
    throw InputError("jobs", "at most " + format_number(kMaxJobs) + " jobs", std::to_string(count));
  const int jobs = given ? copy_jobs(L, given, count) : 0;
  if (options.push("fn") != LUA_TFUNCTION)
    throw InputError("fn", "a function(job, i)", describe_value(L, -1));
  const int fn = lua_gettop(L);
  MapColumns columns{options.strings("columns")};
  for (std::size_t i = 0; i < columns.fixed.size(); ++i) {
    const std::string& name = columns.fixed[i];
    const std::string where = "columns[" + std::to_string(i + 1) + "]";
    if (name.empty() || name == "job")
      throw InputError(where, "a name other than job (hop.map writes it)", "\"" + name + "\"");
    if (std::find(columns.fixed.begin(), columns.fixed.begin() + i, name) !=
        columns.fixed.begin() + i)
      throw InputError(where, "a name not given before", "\"" + name + "\" twice");
  }
  const int identity = options.push("identity") == LUA_TNIL ? 0 : lua_gettop(L);
  StudyCall call = read_study_call(options, false);
  options.finish();

  Study study;
  study.cells = count;
  study.key_columns = {"job"};
  study.key_units = {""};
  study.key = [](std::size_t cell) { return std::vector<double>{static_cast<double>(cell + 1)}; };
  study.value_columns = columns.fixed;
  study.make_worker = [&] { return std::make_unique<MapWorker>(fn, jobs, columns); };
  study.thread_safe = false;
  study.identity = {{"study", "hop.map"},
                    {"jobs", jobs ? value_identity(L, jobs) : nlohmann::json(count)},
                    {"fn", value_identity(L, fn)},
                    {"identity", identity ? value_identity(L, identity) : nullptr}};
  return run_study_call(L, options, study, std::move(call),
                        [&](const StudyResult& result) { return study_trace(study, result); });
}

}  // namespace

void open_map(lua_State* L, int hop) {
  set_function(L, hop, "map", protected_function<map>, map_spec());
  lua_createtable(L, 0, 3);
  set_integer(L, "rank", mpi::rank());
  set_integer(L, "size", mpi::size());
  set_boolean(L, "built", mpi::built_with_mpi());
  lua_setfield(L, hop, "mpi");
}

}  // namespace hoplab::lua
