#pragma once
// The working parts of the cell engine (private to src/analysis): where workers get cells and
// leave their results (CellSource), the worker pool of one process (compute_cells), and the
// results of a study on the process that owns them (StudyState: the only process, or rank 0).
#include <atomic>
#include <cstddef>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "hoplab/analysis/cell_engine.hpp"
#include "hoplab/analysis/checkpoint.hpp"

namespace hoplab::engine {

class CellSource {
 public:
  virtual ~CellSource() = default;
  // The next cell for a worker of this process; nullopt when none is left for it or the study
  // stops. May wait (an MPI rank waits for rank 0 to send cells).
  virtual std::optional<std::size_t> next() = 0;
  virtual void finish(std::size_t cell, CellResult result) = 0;
  // A worker stopped at Ctrl-C; `cell` stays unfinished.
  virtual void interrupted(std::size_t cell) = 0;
  // An error that is no cell's (a checkpoint that cannot be written): the study stops with it.
  virtual void fatal(const std::string& message) = 0;
};

// Computes cells from `source` until it has none: on `workers` threads, or on the calling
// thread when the study is not thread_safe or workers is 1. `tick` runs on the calling thread,
// between cells when it computes, else about ten times a second.
void compute_cells(const Study& study, CellSource& source, int workers,
                   const std::function<void()>& tick);

class StudyState final : public CellSource {
 public:
  // Takes the journal's records as finished cells (a failed one only when on_error records
  // failures; under stop it is computed again).
  StudyState(const Study& study, OnError on_error, Checkpoint* journal);

  std::optional<std::size_t> next() override;
  void finish(std::size_t cell, CellResult result) override;
  void interrupted(std::size_t cell) override;
  void fatal(const std::string& message) override;

  std::vector<std::size_t> take(std::size_t count);  // cells for another rank, in order
  void stop_interrupted();                           // Ctrl-C on another rank
  bool stopping() const { return stopping_; }
  bool exhausted() const;  // every cell handed out
  std::size_t done() const;
  std::size_t total() const { return total_; }
  StudyEnd end() const;
  StudyResult take_result();  // after the last worker is done

 private:
  void stop(StudyEnd end, std::size_t cell, const std::string& message);

  mutable std::mutex mutex_;
  OnError on_error_;
  Checkpoint* journal_;
  std::size_t total_;
  std::vector<std::size_t> todo_;
  std::size_t cursor_ = 0;
  StudyResult result_;
  std::atomic<bool> stopping_{false};
};

}  // namespace hoplab::engine
