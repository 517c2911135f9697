// Staged studies (Study::advance, engine/cell_engine.hpp): cells whose work comes in stages
// of tasks give, for any worker count, the rows a formula here predicts, which are also the
// rows of the whole-cell computation; one cell's tasks run on several workers at once; a task
// or an advance that raises fails its cell only; Ctrl-C keeps finished cells; a checkpointed
// staged study resumes without computing a cell again.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include "hoplab/core/interrupt.hpp"
#include "hoplab/engine/byte_codec.hpp"
#include "hoplab/engine/cell_engine.hpp"

namespace hoplab {
namespace {

// Cell i has i % 4 + 1 + extra_parts parts. Stage 0 gives i (u64); the next stage, whose id is
// kPartsStage (not 1: ids are the study's, not positions), has one task per part p with input
// (i as u64, p as u32), which gives sqrt(i) + p (f64); the rows are one per part,
// (p, sqrt(i) + p). Cells whose index is in `failing_task` raise in part 1 of that stage, cell
// `failing_advance` in its advance.
constexpr std::uint32_t kPartsStage = 7;
struct Recipe {
  std::size_t failing_task = SIZE_MAX, failing_advance = SIZE_MAX;
  std::chrono::milliseconds task_time{0};
  std::size_t extra_parts = 0;
};

std::size_t parts(const Recipe& recipe, std::size_t cell) {
  return cell % 4 + 1 + recipe.extra_parts;
}

class PartsWorker final : public CellWorker {
 public:
  PartsWorker(const Recipe& recipe, std::mutex& mutex, std::set<std::thread::id>& threads,
              std::atomic<int>& computed)
      : recipe_(recipe), mutex_(mutex), threads_(threads), computed_(computed) {}

  CellRows compute(std::size_t cell) override {
    ++computed_;
    CellRows rows;
    for (std::size_t p = 0; p < parts(recipe_, cell); ++p) {
      if (cell == recipe_.failing_task && p == 1) throw std::runtime_error("part 1 raised");
      rows.values.insert(rows.values.end(), {double(p), std::sqrt(double(cell)) + double(p)});
    }
    if (cell == recipe_.failing_advance) throw std::runtime_error("advance raised");
    return rows;
  }

  StagePayload compute_task(const CellTask& task) override {
    std::this_thread::sleep_for(recipe_.task_time);
    ByteWriter out;
    if (task.stage == 0) {
      ++computed_;
      out.u64(task.cell);
      return out.take();
    }
    if (task.stage != kPartsStage) throw std::logic_error("no such stage");
    {
      std::lock_guard<std::mutex> lock(mutex_);
      threads_.insert(std::this_thread::get_id());
    }
    if (task.cell == recipe_.failing_task && task.part == 1)
      throw std::runtime_error("part 1 raised");
    ByteReader in(task.input);
    const auto cell = static_cast<double>(in.u64());
    const std::uint32_t part = in.u32();
    in.expect_end();
    out.f64(std::sqrt(cell) + part);
    return out.take();
  }

 private:
  const Recipe& recipe_;
  std::mutex& mutex_;
  std::set<std::thread::id>& threads_;
  std::atomic<int>& computed_;
};

class StagedStudyTest : public ::testing::Test {
 protected:
  Study study(std::size_t cells) {
    Study s;
    s.cells = cells;
    s.key_columns = {"job"};
    s.key_units = {""};
    s.key = [](std::size_t i) { return std::vector<double>{double(i)}; };
    s.value_columns = {"part", "value"};
    s.value_units = {"", ""};
    s.make_worker = [this] {
      return std::make_unique<PartsWorker>(recipe_, mutex_, threads_, computed_);
    };
    s.advance = [this](std::size_t cell, const std::vector<StageOutputs>& stages) {
      CellPlan plan;
      if (stages.back().stage == 0) {
        plan.stage = kPartsStage;
        for (std::size_t p = 0; p < parts(recipe_, cell); ++p) {
          ByteWriter input;
          input.raw(stages[0].parts.at(0));  // the cell, as stage 0 gave it
          input.u32(static_cast<std::uint32_t>(p));
          plan.tasks.push_back(input.take());
        }
        return plan;
      }
      EXPECT_EQ(stages.back().stage, kPartsStage);
      if (cell == recipe_.failing_advance) throw std::runtime_error("advance raised");
      for (std::size_t p = 0; p < stages[1].parts.size(); ++p) {
        ByteReader in(stages[1].parts[p]);
        plan.rows.values.insert(plan.rows.values.end(), {double(p), in.f64()});
      }
      return plan;
    };
    s.identity = {{"test", "staged parts"}};
    return s;
  }

  StudyResult run(const Study& s, int workers, OnError on_error = OnError::stop,
                  const std::string& checkpoint = "") {
    EngineOptions options;
    options.workers = workers;
    options.on_error = on_error;
    options.checkpoint = checkpoint;
    return run_study(s, options);
  }

  // The rows cell i must have, from the formula.
  void expect_rows(const CellResult& cell, std::size_t i) const {
    ASSERT_EQ(cell.status, CellStatus::done) << "cell " << i << ": " << cell.message;
    ASSERT_EQ(cell.rows.values.size(), 2 * parts(recipe_, i)) << "cell " << i;
    for (std::size_t p = 0; p < parts(recipe_, i); ++p) {
      EXPECT_EQ(cell.rows.values[2 * p], double(p));
      EXPECT_DOUBLE_EQ(cell.rows.values[2 * p + 1], std::sqrt(double(i)) + double(p));
    }
  }

  Recipe recipe_;
  std::mutex mutex_;
  std::set<std::thread::id> threads_;
  std::atomic<int> computed_{0};
};

TEST_F(StagedStudyTest, RowsFollowTheFormulaForAnyWorkerCountWholeOrInStages) {
  const Study s = study(37);
  for (int workers : {1, 2, 3, 5}) {
    SCOPED_TRACE("workers " + std::to_string(workers));
    const StudyResult result = run(s, workers);
    ASSERT_EQ(result.end, StudyEnd::complete);
    EXPECT_EQ(result.cells_done, 37u);
    for (std::size_t i = 0; i < 37; ++i) expect_rows(result.cells[i], i);
  }
}

TEST_F(StagedStudyTest, OneCellsTasksRunOnSeveralWorkersAtOnce) {
  recipe_.task_time = std::chrono::milliseconds(30);
  recipe_.extra_parts = 5;  // the only cell has 6 tasks in stage 1
  const StudyResult result = run(study(1), 2);
  ASSERT_EQ(result.end, StudyEnd::complete);
  expect_rows(result.cells[0], 0);
  EXPECT_EQ(threads_.size(), 2u) << "the cell's tasks all ran on one worker";
}

TEST_F(StagedStudyTest, ATaskOrAnAdvanceThatRaisesFailsItsCellOnly) {
  recipe_.failing_task = 5;
  recipe_.failing_advance = 10;
  const Study s = study(16);
  for (int workers : {1, 2}) {
    SCOPED_TRACE("workers " + std::to_string(workers));
    const StudyResult recorded = run(s, workers, OnError::record);
    ASSERT_EQ(recorded.end, StudyEnd::complete);
    EXPECT_EQ(recorded.cells_failed, 2u);
    EXPECT_EQ(recorded.cells[5].message, "part 1 raised");
    EXPECT_EQ(recorded.cells[10].message, "advance raised");
    for (std::size_t i = 0; i < 16; ++i)
      if (i != 5 && i != 10) expect_rows(recorded.cells[i], i);
    const StudyResult stopped = run(s, workers, OnError::stop);
    EXPECT_EQ(stopped.end, StudyEnd::failed);
    EXPECT_EQ(stopped.failed_cell, 5u);
  }
}

TEST_F(StagedStudyTest, CtrlCKeepsTheFinishedCellsWhole) {
  recipe_.task_time = std::chrono::milliseconds(1);
  const Study s = study(2000);
  clear_interrupt();
  EngineOptions options;
  options.workers = 2;
  options.progress = [](std::size_t, std::size_t) { request_interrupt(); };
  const StudyResult result = run_study(s, options);
  clear_interrupt();
  EXPECT_EQ(result.end, StudyEnd::interrupted);
  EXPECT_GT(result.cells_done, 0u);
  EXPECT_LT(result.cells_done, 2000u);
  std::size_t done = 0;
  for (std::size_t i = 0; i < result.cells.size(); ++i) {
    if (result.cells[i].status == CellStatus::pending) continue;
    ++done;
    expect_rows(result.cells[i], i);
  }
  EXPECT_EQ(done, result.cells_done);
}

TEST_F(StagedStudyTest, ACheckpointedStudyResumesWithoutComputingACellAgain) {
  const std::filesystem::path journal =
      std::filesystem::temp_directory_path() /
      ("hoplab_staged_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
       std::to_string(reinterpret_cast<std::uintptr_t>(this)) + ".ckpt");
  std::filesystem::remove(journal);
  const Study s = study(50);
  const StudyResult first = run(s, 2, OnError::stop, journal.string());
  ASSERT_EQ(first.end, StudyEnd::complete);
  computed_ = 0;
  const StudyResult again = run(s, 2, OnError::stop, journal.string());
  std::filesystem::remove(journal);
  EXPECT_EQ(computed_.load(), 0);
  EXPECT_EQ(again.cells_resumed, 50u);
  for (std::size_t i = 0; i < 50; ++i) expect_rows(again.cells[i], i);
}

}  // namespace
}  // namespace hoplab
