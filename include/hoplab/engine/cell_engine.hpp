#pragma once
// The one engine behind every study (hop.sweep, m:stability_map, hop.map, and any later grid
// analysis): a study is N independent cells, each computed into rows by a worker that owns
// its own workspaces of the models it shares (StepModel::make_data()). Results are ordered by
// cell and are the same for any number of worker threads or MPI ranks, and progress, Ctrl-C,
// cell errors and checkpoints behave the same for every study.
//
// - Threads. A study runs on `workers` threads of this process. When a study is not
//   thread_safe (a Lua terrain or callback, which must run on the thread that owns the Lua
//   state) the calling thread computes every cell itself.
// - MPI. Under mpirun (engine/mpi.hpp) every rank runs the same study; rank 0 hands cells to the
//   ranks as they ask for them (and computes too), gathers the results and gives them to every
//   rank, so each rank's script sees the same result.
// - Ctrl-C (core/interrupt.hpp) stops the study: the finished cells are kept
//   (end = interrupted); a cell being computed then is not finished.
// - A cell that throws is, as OnError says, either the end of the study (end = failed, with the
//   cell's message) or recorded as failed and the study goes on.
// - Checkpoints (engine/checkpoint.hpp): each finished cell is appended to a journal; a rerun
//   with the same journal computes only the cells not in it, and ends with exactly the result
//   of an uninterrupted run. A journal of another study is refused.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hoplab/core/trace.hpp"

namespace hoplab {

// The rows one cell produced: `values` holds rows x columns numbers, row after row.
struct CellRows {
  // Names of the values; empty: the study's value_columns (a study with fixed columns).
  std::vector<std::string> columns;
  std::vector<double> values;
  std::size_t row_count(std::size_t study_columns) const;
};

enum class CellStatus : std::uint8_t { pending = 0, done = 1, failed = 2 };

struct CellResult {
  CellStatus status = CellStatus::pending;
  CellRows rows;        // done
  std::string message;  // failed: what the cell threw
};

// A staged study's task input or output: bytes that the study's own codec for that stage wrote
// (engine/byte_codec.hpp: ints as ints, flags as flags, doubles bit for bit). The engine carries
// them between threads and ranks and never reads them.
using StagePayload = std::string;

// A piece of one cell of a staged study (Study::advance): part `part` of the stage whose id is
// `stage` (the study's own numbering; the first stage of every cell is 0, one task without
// input), with the input the cell's previous stage planned for it.
struct CellTask {
  std::size_t cell = 0;
  std::uint32_t stage = 0, part = 0;
  StagePayload input;
};

// Computes cells on one worker thread (made once per worker: its own model copies).
class CellWorker {
 public:
  virtual ~CellWorker() = default;
  // The rows of cell `index` (0-based), the whole cell at once. An exception fails the cell;
  // hoplab::Interrupted stops the study.
  virtual CellRows compute(std::size_t index) = 0;
  // A staged study's task: its output, which Study::advance reads. The same exceptions as
  // compute. Only a study with stages calls it, and its worker must override it.
  virtual StagePayload compute_task(const CellTask& task);
};

// The outputs of one finished stage of a cell: its id and each part's output.
struct StageOutputs {
  std::uint32_t stage = 0;
  std::vector<StagePayload> parts;
};

// What comes after a stage of a cell: the next stage (its id and one input per task), or, when
// there are no tasks, the cell's rows.
struct CellPlan {
  std::uint32_t stage = 0;
  std::vector<StagePayload> tasks;
  CellRows rows;
};

struct Study {
  std::size_t cells = 0;
  // The columns that name a cell (alpha, k, E; a job number), and each cell's values of them.
  std::vector<std::string> key_columns, key_units;
  std::function<std::vector<double>(std::size_t)> key;
  // The columns a cell computes; empty when each cell names its own (CellRows::columns).
  std::vector<std::string> value_columns, value_units;
  // Makes a worker; called on the thread that will use it.
  std::function<std::unique_ptr<CellWorker>()> make_worker;
  bool thread_safe = true;  // false: the calling thread computes every cell
  // A staged study: cells whose work splits into stages of independent tasks (a sweep cell's
  // basin search: its fixed points, then the fate of each scanned height, then each basin edge),
  // which the workers and ranks share as they share cells, so one costly cell does not keep a
  // study on one core. After each stage of a cell, advance(cell, stages) says what comes next
  // from the stages finished so far (in order, the last one just finished); it runs on the
  // process that owns the results, under the engine's lock, and must depend on nothing but its
  // arguments, so the rows are those compute(cell) gives. Empty: each cell is one task. A study
  // on one worker thread in one process computes whole cells.
  std::function<CellPlan(std::size_t cell, const std::vector<StageOutputs>& stages)> advance;
  // What the results depend on (grid, model parameters, ...); a checkpoint records it, with the
  // cell count, the columns and the hoplab version, and refuses to resume another.
  nlohmann::json identity;
};

enum class OnError { stop, record };

struct EngineOptions {
  // Worker threads in this process; 0: the cores this process may use (its CPU affinity, as
  // taskset or Slurm's --cpus-per-task set it) shared among the MPI ranks on the machine.
  int workers = 0;
  OnError on_error = OnError::stop;
  std::string checkpoint;  // the journal's path; empty: none
  // Resume a journal whose study has parts hoplab cannot compare (checkpoint.hpp); false: such
  // a journal with records is refused.
  bool trust_checkpoint = false;
  // Called on the calling thread, about ten times a second and once at the end (rank 0 only
  // under MPI, counting every rank's cells).
  std::function<void(std::size_t done, std::size_t total)> progress;
};

enum class StudyEnd { complete, interrupted, failed };

struct StudyResult {
  std::vector<CellResult> cells;  // by cell; pending when the study ended before them
  std::size_t cells_done = 0;     // finished cells (failed ones included)
  std::size_t cells_failed = 0;
  std::size_t cells_resumed = 0;  // of cells_done, those read from the checkpoint
  StudyEnd end = StudyEnd::complete;
  std::size_t failed_cell = 0;  // end == failed: the cell that stopped the study
  std::string message;          // end == failed: its error (failed_cell = kNoCell: not a cell's)
  // What opening the checkpoint found worth saying ("dropped a partial last record ..."); rank 0.
  std::string checkpoint_note;
  // The parts of the study's identity hoplab could not compare, when its cells were resumed on
  // trust (EngineOptions::trust_checkpoint): "/pointer: why".
  std::vector<std::string> resumed_unverified;
  static constexpr std::size_t kNoCell = static_cast<std::size_t>(-1);
};

// Runs the study. InputError for workers < 0, a checkpoint that cannot be written or was
// written for another study; the checkpoint is opened before any cell runs.
StudyResult run_study(const Study& study, const EngineOptions& options);

// Every finished cell's rows in cell order, each row its key then its values; a failed cell
// gives one row of its key and NaN. With per-cell columns the value columns are their union in
// order of first appearance (missing values NaN). Metadata: complete, cells_done, cells_total,
// cells_failed, failed_cells ([{cell (1-based), message}]) when some failed, and resume =
// "trust" with resumed_unverified when cells were resumed on trust.
Trace study_trace(const Study& study, const StudyResult& result);
// resume = "trust" and resumed_unverified in a trace's metadata when `result` was resumed on
// trust; nothing otherwise. For the traces a study's caller makes of its result.
void record_trusted_resume(Trace& trace, const StudyResult& result);

// "cell 7 (alpha = 0.2, k = 4000)": a cell (0-based `index`) as messages name it.
std::string describe_cell(const Study& study, std::size_t index);

// The workers a study gets from options.workers (>= 1).
int worker_count(int workers);

}  // namespace hoplab
