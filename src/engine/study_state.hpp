#pragma once
// The working parts of the cell engine (private to src/engine): where workers get tasks (whole
// cells, or the stages' tasks of a staged study) and leave their results (CellSource), the worker
// pool of one process (compute_cells), and the results of a study on the process that owns them
// (StudyState: the only process, or rank 0).
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hoplab/engine/cell_engine.hpp"
#include "hoplab/engine/checkpoint.hpp"

namespace hoplab::engine {

// What a worker made of a task: a whole cell's rows, or a staged task's output.
struct TaskResult {
  CellStatus status = CellStatus::pending;
  CellRows rows;        // a whole cell, done
  StagePayload output;  // a staged task, done
  std::string message;  // failed: what it threw
};

class CellSource {
 public:
  explicit CellSource(bool staged) : staged_(staged) {}
  virtual ~CellSource() = default;
  // The next task for a worker of this process (a whole cell unless staged); nullopt when none
  // is left for it or the study stops. May wait (for rank 0 to send work, or for the other
  // stages of open cells).
  virtual std::optional<CellTask> next() = 0;
  virtual void finish(const CellTask& task, TaskResult result) = 0;
  // A worker stopped at Ctrl-C; its task stays unfinished.
  virtual void interrupted() = 0;
  // An error that is no cell's (a checkpoint that cannot be written): the study stops with it.
  virtual void fatal(const std::string& message) = 0;
  // true: cells come in the tasks of their stages (Study::advance); false: whole cells.
  bool staged() const { return staged_; }

 private:
  bool staged_;
};

// Computes tasks from `source` until it has none: on `workers` threads, or on the calling
// thread when the study is not thread_safe or workers is 1. `tick` runs on the calling thread,
// between tasks when it computes, else about ten times a second.
void compute_cells(const Study& study, CellSource& source, int workers,
                   const std::function<void()>& tick);

class StudyState final : public CellSource {
 public:
  // Takes the journal's records as finished cells (a failed one only when on_error records
  // failures; under stop it is computed again). `staged`: hand out a staged study's cells as
  // the tasks of their stages.
  StudyState(const Study& study, OnError on_error, Checkpoint* journal, bool staged);

  // Called after anything that may give another rank work or stop the study (a task finished,
  // a stop), outside the lock; the MPI dispatcher wakes on it. Set before any worker starts.
  void on_change(std::function<void()> listener) { listener_ = std::move(listener); }

  std::optional<CellTask> next() override;
  // Journals a cell this finishes after the lock is released (the write and its fsync do not
  // hold up the other workers).
  void finish(const CellTask& task, TaskResult result) override;
  void interrupted() override;
  void fatal(const std::string& message) override;

  // Up to `count` tasks for another rank, without waiting (none while every task left waits for
  // a stage still being computed).
  std::vector<CellTask> take(std::size_t count);
  bool stopping() const { return stopping_; }
  bool exhausted() const;  // every task handed out, and no open cell can give more
  std::size_t done() const;
  std::size_t total() const { return total_; }
  StudyEnd end() const;
  StudyResult take_result();  // after the last worker is done

 private:
  // A staged cell between its first task and its rows.
  struct OpenCell {
    std::vector<StageOutputs> stages;  // the finished ones, then the current one
    std::vector<bool> received;        // of the current stage, by part
    std::size_t missing = 0;
  };

  // Under the lock; `record` gets the journal record of a cell that finished, if any.
  std::optional<CellTask> ready_task();
  void finish_task(const CellTask& task, TaskResult result, std::string& record);
  void advance(std::size_t cell, OpenCell& open, std::string& record);
  void finish_cell(std::size_t cell, CellResult result, std::string& record);
  void stop(StudyEnd end, std::size_t cell, const std::string& message);
  void changed() const {
    if (listener_) listener_();
  }

  const Study& study_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;  // a task is ready, a cell closed, or the study stops
  OnError on_error_;
  Checkpoint* journal_;
  std::size_t total_;
  std::vector<std::size_t> todo_;
  std::size_t cursor_ = 0;
  // Tasks of open cells by (cell, part): the earliest cell's first, so a cell's last stage
  // (a long basin edge) starts as soon as it can instead of after later cells' tasks, and cells
  // finish roughly in order.
  std::map<std::pair<std::size_t, std::uint32_t>, CellTask> ready_;
  std::map<std::size_t, OpenCell> open_;
  StudyResult result_;
  std::atomic<bool> stopping_{false};
  std::function<void()> listener_;
};

}  // namespace hoplab::engine
