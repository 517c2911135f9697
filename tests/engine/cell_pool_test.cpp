// The worker pool (src/engine/cell_pool.cpp) against a task source that runs out of memory on a
// worker thread: the pool must report it, not let the exception end the process.
#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <new>
#include <string>

#include "study_state.hpp"

namespace hoplab::engine {
namespace {

class Worker final : public CellWorker {
 public:
  CellRows compute(std::size_t cell) override {
    CellRows rows;
    rows.values = {static_cast<double>(cell)};
    return rows;
  }
};

// Hands out `cells` tasks; the `fail_at`-th call of next() throws std::bad_alloc, as a
// std::map insertion under a memory limit does.
class ExhaustedSource final : public CellSource {
 public:
  ExhaustedSource(int cells, int fail_at) : CellSource(false), cells_(cells), fail_at_(fail_at) {}
  std::optional<CellTask> next() override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (++calls_ == fail_at_) throw std::bad_alloc();
    if (handed_ == cells_ || !fatal_.empty()) return std::nullopt;
    CellTask task;
    task.cell = static_cast<std::size_t>(handed_++);
    return task;
  }
  void finish(const CellTask&, TaskResult) override { ++finished_; }
  void interrupted() override {}
  void fatal(const std::string& message) override {
    std::lock_guard<std::mutex> lock(mutex_);
    fatal_ = message;
  }
  std::string fatal_message() {
    std::lock_guard<std::mutex> lock(mutex_);
    return fatal_;
  }
  int finished() const { return finished_.load(); }

 private:
  std::mutex mutex_;
  int cells_, fail_at_, calls_ = 0, handed_ = 0;
  std::atomic<int> finished_{0};
  std::string fatal_;
};

Study small_study(std::size_t cells) {
  Study study;
  study.cells = cells;
  study.key_columns = {"cell"};
  study.key_units = {""};
  study.key = [](std::size_t cell) { return std::vector<double>{static_cast<double>(cell)}; };
  study.value_columns = {"value"};
  study.value_units = {""};
  study.make_worker = [] { return std::make_unique<Worker>(); };
  return study;
}

// Regression: a bad_alloc thrown while a worker thread took its next task left the thread and
// terminated hoplab ("terminate called after throwing an instance of 'std::bad_alloc'"), seen
// under `ulimit -v` in MemoryLimitTest.
TEST(CellPool, MemoryRunningOutOnAWorkerThreadStopsTheStudyWithOutOfMemory) {
  for (int fail_at : {1, 2, 5}) {
    ExhaustedSource source(20, fail_at);
    compute_cells(small_study(20), source, 2, {});
    EXPECT_EQ(source.fatal_message(), "out of memory") << fail_at;
    EXPECT_LE(source.finished(), 20) << fail_at;
  }
}

}  // namespace
}  // namespace hoplab::engine
