// The cell engine (engine/cell_engine.hpp) on studies whose cells have known results: order
// by cell and independence of the worker count, per-cell columns, failing cells under both
// on_error choices, Ctrl-C, the thread each worker runs on, and bad input.
#include "hoplab/engine/cell_engine.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/interrupt.hpp"

namespace hoplab {
namespace {

// Cell i gives i % 3 rows; row r holds (i + r / 10, sqrt(i)), written here from the formula, so
// the engine's output is checked against a value computed independently of it. Cells sleep a
// little, differently, so that workers finish them out of order.
class SquareRoots final : public CellWorker {
 public:
  explicit SquareRoots(std::size_t fail_every) : fail_every_(fail_every) {}
  CellRows compute(std::size_t i) override {
    if (std::this_thread::get_id() != made_on_) throw std::logic_error("worker changed thread");
    std::this_thread::sleep_for(std::chrono::microseconds(100 * ((i * 7) % 5)));
    if (fail_every_ && i % fail_every_ == fail_every_ - 1)
      throw std::runtime_error("cell " + std::to_string(i) + " raised");
    CellRows rows;
    for (std::size_t r = 0; r < i % 3; ++r) {
      rows.values.push_back(i + r / 10.0);
      rows.values.push_back(std::sqrt(static_cast<double>(i)));
    }
    return rows;
  }

 private:
  std::size_t fail_every_;
  std::thread::id made_on_ = std::this_thread::get_id();
};

Study square_roots(std::size_t cells, std::size_t fail_every = 0) {
  Study study;
  study.cells = cells;
  study.key_columns = {"job"};
  study.key_units = {""};
  study.key = [](std::size_t i) { return std::vector<double>{static_cast<double>(i + 1)}; };
  study.value_columns = {"a", "b"};
  study.value_units = {"m", "s"};
  study.make_worker = [fail_every] { return std::make_unique<SquareRoots>(fail_every); };
  study.identity = {{"test", "square roots"}};
  return study;
}

StudyResult run(const Study& study, int workers, OnError on_error = OnError::stop) {
  EngineOptions options;
  options.workers = workers;
  options.on_error = on_error;
  return run_study(study, options);
}

TEST(CellEngine, RowsAreInCellOrderAndTheSameForAnyWorkerCount) {
  const Study study = square_roots(40);
  for (int workers : {1, 2, 3, 5}) {
    SCOPED_TRACE("workers " + std::to_string(workers));
    const StudyResult result = run(study, workers);
    ASSERT_EQ(result.end, StudyEnd::complete);
    EXPECT_EQ(result.cells_done, 40u);
    const Trace trace = study_trace(study, result);
    EXPECT_EQ(trace.names(), (std::vector<std::string>{"job", "a", "b"}));
    EXPECT_EQ(trace.units(), (std::vector<std::string>{"", "m", "s"}));
    std::size_t row = 0;
    for (std::size_t i = 0; i < 40; ++i)
      for (std::size_t r = 0; r < i % 3; ++r, ++row) {
        ASSERT_LT(row, trace.row_count());
        EXPECT_EQ(trace.column("job")[row], static_cast<double>(i + 1));
        EXPECT_EQ(trace.column("a")[row], i + r / 10.0);
        EXPECT_EQ(trace.column("b")[row], std::sqrt(static_cast<double>(i)));
      }
    EXPECT_EQ(trace.row_count(), row);
    EXPECT_EQ(trace.metadata()["complete"], true);
    EXPECT_EQ(trace.metadata()["cells_total"], 40);
  }
}

TEST(CellEngine, CellsThatNameTheirOwnColumnsGiveTheirUnionInOrderOfFirstAppearance) {
  Study study = square_roots(3);
  study.value_columns.clear();
  study.value_units.clear();
  struct Named final : CellWorker {
    CellRows compute(std::size_t i) override {
      if (i == 0) return {{"y"}, {1.5}};
      if (i == 1) return {{"vx", "y"}, {2.0, 3.0, 4.0, 5.0}};  // two rows
      return {};                                               // no row at all
    }
  };
  study.make_worker = [] { return std::make_unique<Named>(); };
  const Trace trace = study_trace(study, run(study, 2));
  EXPECT_EQ(trace.names(), (std::vector<std::string>{"job", "y", "vx"}));
  EXPECT_EQ(trace.units()[1], "m");  // the documented unit of y
  ASSERT_EQ(trace.row_count(), 3u);
  EXPECT_EQ(trace.column("y")[0], 1.5);
  EXPECT_TRUE(std::isnan(trace.column("vx")[0]));
  EXPECT_EQ(trace.column("y")[1], 3.0);
  EXPECT_EQ(trace.column("vx")[2], 4.0);
  EXPECT_EQ(trace.column("job")[2], 2);
}

TEST(CellEngine, RecordedFailuresKeepTheirMessageAndTheStudyGoesOn) {
  const Study study = square_roots(20, 7);  // cells 6 and 13 raise
  const StudyResult result = run(study, 2, OnError::record);
  EXPECT_EQ(result.end, StudyEnd::complete);
  EXPECT_EQ(result.cells_done, 20u);
  EXPECT_EQ(result.cells_failed, 2u);
  EXPECT_EQ(result.cells[6].status, CellStatus::failed);
  EXPECT_EQ(result.cells[6].message, "cell 6 raised");
  EXPECT_EQ(result.cells[13].status, CellStatus::failed);
  EXPECT_EQ(result.cells[14].status, CellStatus::done);
  const Trace trace = study_trace(study, result);
  const auto& failed = trace.metadata()["failed_cells"];
  ASSERT_EQ(failed.size(), 2u);
  EXPECT_EQ(failed[0]["cell"], 7);
  EXPECT_EQ(failed[1]["message"], "cell 13 raised");
  // A failed cell is one row of its key and NaN.
  std::size_t row = 0;
  for (std::size_t i = 0; i < 6; ++i) row += i % 3;
  EXPECT_EQ(trace.column("job")[row], 7);
  EXPECT_TRUE(std::isnan(trace.column("a")[row]));
}

TEST(CellEngine, AFailureUnderStopEndsTheStudyNamingTheCell) {
  const Study study = square_roots(200, 10);  // cell 9 raises first
  const StudyResult result = run(study, 1);
  EXPECT_EQ(result.end, StudyEnd::failed);
  EXPECT_EQ(result.failed_cell, 9u);
  EXPECT_EQ(result.message, "cell 9 raised");
  EXPECT_EQ(result.cells_done, 10u);  // one worker: cells 0-8 done, then 9 failed
  EXPECT_EQ(describe_cell(study, 9), "cell 10 (job = 10)");
  const StudyResult two = run(study, 2);
  EXPECT_EQ(two.end, StudyEnd::failed);
  EXPECT_EQ(two.failed_cell, 9u);  // the lowest failing cell that was reached
  EXPECT_LT(two.cells_done, 200u);
}

TEST(CellEngine, CtrlCKeepsTheFinishedCells) {
  const Study study = square_roots(5000);
  clear_interrupt();
  EngineOptions options;
  options.workers = 2;
  options.progress = [](std::size_t, std::size_t) { request_interrupt(); };
  const StudyResult result = run_study(study, options);
  clear_interrupt();
  EXPECT_EQ(result.end, StudyEnd::interrupted);
  EXPECT_GT(result.cells_done, 0u);
  EXPECT_LT(result.cells_done, 5000u);
  std::size_t done = 0;
  for (std::size_t i = 0; i < result.cells.size(); ++i) {
    if (result.cells[i].status != CellStatus::done) continue;
    ++done;
    ASSERT_EQ(result.cells[i].rows.values.size(), 2 * (i % 3));
  }
  EXPECT_EQ(done, result.cells_done);
  EXPECT_EQ(study_trace(study, result).metadata()["complete"], false);

  request_interrupt();  // pending before the start: no cell runs
  const StudyResult none = run(study, 2);
  clear_interrupt();
  EXPECT_EQ(none.end, StudyEnd::interrupted);
  EXPECT_EQ(none.cells_done, 0u);
}

TEST(CellEngine, EachWorkerHasItsOwnThreadAndAStudyThatIsNotThreadSafeRunsOnTheCaller) {
  Study study = square_roots(30);
  std::mutex mutex;
  std::set<std::thread::id> threads;
  study.make_worker = [&] {
    std::lock_guard<std::mutex> lock(mutex);
    threads.insert(std::this_thread::get_id());
    return std::make_unique<SquareRoots>(0);  // it throws if computed on another thread
  };
  EXPECT_EQ(run(study, 2).end, StudyEnd::complete);
  EXPECT_EQ(run(study, 2).cells_failed, 0u);
  EXPECT_FALSE(threads.count(std::this_thread::get_id()));
  EXPECT_LE(threads.size(), 4u);  // one worker per thread, made once (two runs of two)
  threads.clear();
  study.thread_safe = false;
  EXPECT_EQ(run(study, 4).cells_failed, 0u);
  EXPECT_EQ(threads, std::set<std::thread::id>{std::this_thread::get_id()});
}

TEST(CellEngine, WorkersBelowZeroAreAnInputError) {
  try {
    run(square_roots(3), -2);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "workers must be >= 1 (0: every core), got -2");
  }
  EXPECT_GE(worker_count(0), 1);
  EXPECT_EQ(worker_count(3), 3);
}

}  // namespace
}  // namespace hoplab
