#include "hoplab/engine/cell_engine.hpp"

#include <sched.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <stdexcept>
#include <thread>

#include "distributed_study.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/core/units.hpp"
#include "hoplab/core/version.hpp"
#include "hoplab/engine/byte_codec.hpp"
#include "hoplab/engine/checkpoint.hpp"
#include "hoplab/engine/mpi.hpp"
#include "study_state.hpp"

namespace hoplab {
namespace {

std::atomic<std::uint64_t> distributed_studies{0};

// What a checkpoint must match: the study's own identity, its shape and the hoplab version.
nlohmann::json full_identity(const Study& study) {
  return {{"hoplab_version", kVersion},
          {"cells", study.cells},
          {"key_columns", study.key_columns},
          {"value_columns", study.value_columns},
          {"study", study.identity}};
}

// Calls `progress` at most ten times a second.
std::function<void()> throttled_progress(const EngineOptions& options,
                                         const engine::StudyState& state) {
  if (!options.progress) return {};
  auto last = std::make_shared<std::chrono::steady_clock::time_point>();
  return [&options, &state, last] {
    const auto now = std::chrono::steady_clock::now();
    if (now - *last < std::chrono::milliseconds(100)) return;
    *last = now;
    options.progress(state.done(), state.total());
  };
}

std::string checkpoint_note(const Checkpoint& journal, const std::string& path) {
  if (journal.dropped_bytes() == 0) return "";
  return "checkpoint " + path + ": dropped its last " + std::to_string(journal.dropped_bytes()) +
         " bytes (a record cut short or damaged, as a crash leaves it); those cells are computed "
         "again";
}

// The cores this process may run on: its CPU affinity, which taskset and a Slurm allocation
// (--cpus-per-task) narrow, else every core of the machine.
int available_cores() {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0 && CPU_COUNT(&set) > 0) return CPU_COUNT(&set);
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace

std::size_t CellRows::row_count(std::size_t study_columns) const {
  const std::size_t width = columns.empty() ? study_columns : columns.size();
  return width == 0 ? 0 : values.size() / width;
}

StagePayload CellWorker::compute_task(const CellTask& task) {
  throw std::logic_error("cell " + std::to_string(task.cell + 1) +
                         ": a staged study's worker does not compute its tasks");
}

int worker_count(int workers) {
  if (workers < 0) throw InputError("workers", ">= 1 (0: every core)", std::to_string(workers));
  if (workers > 0) return workers;
  const int cores = available_cores();
  return std::max(1, cores / std::max(1, mpi::local_size()));
}

StudyResult run_study(const Study& study, const EngineOptions& options) {
  const int workers = worker_count(options.workers);
  const nlohmann::json identity = full_identity(study);
  const bool distributed = mpi::size() > 1;
  const engine::StudyTicket ticket{distributed ? ++distributed_studies : 0,
                                   fingerprint(identity.dump())};
  if (distributed && mpi::rank() != 0) return engine::join_study(study, workers, ticket);

  std::unique_ptr<Checkpoint> journal;
  if (!options.checkpoint.empty())
    journal = std::make_unique<Checkpoint>(options.checkpoint, identity, study.cells,
                                           options.trust_checkpoint);
  // One worker thread in one process gains nothing from a cell's stages: it computes whole cells.
  const bool staged = distributed || (workers > 1 && study.thread_safe);
  engine::StudyState state(study, options.on_error, journal.get(), staged);
  const std::function<void()> tick = throttled_progress(options, state);
  StudyResult result;
  if (distributed) {
    result = engine::lead_study(study, state, workers, ticket, tick);
  } else {
    engine::compute_cells(study, state, workers, tick);
    result = state.take_result();
  }
  if (journal) {
    result.checkpoint_note = checkpoint_note(*journal, options.checkpoint);
    if (result.cells_resumed > 0) result.resumed_unverified = journal->trusted();
  }
  if (options.progress) options.progress(result.cells_done, study.cells);
  return result;
}

std::string describe_cell(const Study& study, std::size_t index) {
  std::string text = "cell " + std::to_string(index + 1);
  if (!study.key || study.key_columns.empty()) return text;
  const std::vector<double> key = study.key(index);
  for (std::size_t c = 0; c < key.size() && c < study.key_columns.size(); ++c)
    text += (c == 0 ? " (" : ", ") + study.key_columns[c] + " = " + format_number(key[c]);
  return text + ")";
}

namespace {

// The value columns of the trace: the study's, or the union of the cells' own in order of first
// appearance.
std::vector<std::string> value_columns(const Study& study, const StudyResult& result) {
  if (!study.value_columns.empty()) return study.value_columns;
  std::vector<std::string> names;
  for (const CellResult& cell : result.cells)
    for (const std::string& name : cell.rows.columns)
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  return names;
}

std::vector<std::string> value_units(const Study& study, const std::vector<std::string>& names) {
  if (!study.value_columns.empty() && study.value_units.size() == names.size())
    return study.value_units;
  std::vector<std::string> units;
  for (const std::string& name : names) units.push_back(unit_of_column(name));
  return units;
}

void push_cell_rows(Trace& trace, const CellResult& cell, const std::vector<double>& key,
                    const std::vector<std::string>& names) {
  std::vector<std::size_t> slot;  // trace position of each of the cell's own columns
  for (const std::string& name : cell.rows.columns)
    slot.push_back(std::find(names.begin(), names.end(), name) - names.begin());
  const std::size_t width = cell.rows.columns.empty() ? names.size() : cell.rows.columns.size();
  std::vector<double> row(key.size() + names.size());
  for (std::size_t r = 0; r < cell.rows.row_count(names.size()); ++r) {
    std::copy(key.begin(), key.end(), row.begin());
    std::fill(row.begin() + static_cast<std::ptrdiff_t>(key.size()), row.end(), NAN);
    for (std::size_t c = 0; c < width; ++c) {
      const std::size_t to = cell.rows.columns.empty() ? c : slot[c];
      row[key.size() + to] = cell.rows.values[r * width + c];
    }
    trace.push(row);
  }
}

}  // namespace

void record_trusted_resume(Trace& trace, const StudyResult& result) {
  if (result.resumed_unverified.empty()) return;
  trace.metadata()["resume"] = "trust";
  trace.metadata()["resumed_unverified"] = result.resumed_unverified;
}

Trace study_trace(const Study& study, const StudyResult& result) {
  const std::vector<std::string> names = value_columns(study, result);
  std::vector<std::string> columns = study.key_columns, units = study.key_units;
  units.resize(columns.size());
  columns.insert(columns.end(), names.begin(), names.end());
  const std::vector<std::string> more = value_units(study, names);
  units.insert(units.end(), more.begin(), more.end());
  Trace trace(columns, units);
  nlohmann::json failures = nlohmann::json::array();
  for (std::size_t i = 0; i < result.cells.size(); ++i) {
    const CellResult& cell = result.cells[i];
    if (cell.status == CellStatus::pending) continue;
    const std::vector<double> key = study.key ? study.key(i) : std::vector<double>{};
    if (cell.status == CellStatus::done) {
      push_cell_rows(trace, cell, key, names);
      continue;
    }
    std::vector<double> row = key;
    row.resize(columns.size(), NAN);
    trace.push(row);
    failures.push_back({{"cell", i + 1}, {"message", cell.message}});
  }
  trace.metadata()["complete"] = result.end == StudyEnd::complete;
  trace.metadata()["cells_done"] = result.cells_done;
  trace.metadata()["cells_total"] = result.cells.size();
  trace.metadata()["cells_failed"] = result.cells_failed;
  if (!failures.empty()) trace.metadata()["failed_cells"] = failures;
  record_trusted_resume(trace, result);
  return trace;
}

}  // namespace hoplab
