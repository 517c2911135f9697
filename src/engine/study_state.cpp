#include "study_state.hpp"

#include <chrono>
#include <new>

#include "hoplab/core/interrupt.hpp"

namespace hoplab::engine {

StudyState::StudyState(const Study& study, OnError on_error, Checkpoint* journal, bool staged)
    : CellSource(staged && study.advance),
      study_(study),
      on_error_(on_error),
      journal_(journal),
      total_(study.cells) {
  result_.cells.resize(total_);
  if (journal_) {
    for (auto& [cell, record] : journal_->take_records()) {
      if (record.status == CellStatus::failed && on_error_ == OnError::stop) continue;
      result_.cells[cell] = std::move(record);
    }
  }
  for (std::size_t cell = 0; cell < total_; ++cell) {
    const CellResult& c = result_.cells[cell];
    if (c.status == CellStatus::pending) {
      todo_.push_back(cell);
      continue;
    }
    ++result_.cells_done;
    ++result_.cells_resumed;
    if (c.status == CellStatus::failed) ++result_.cells_failed;
  }
}

// A task of an open cell, else the first task of the next cell.
std::optional<CellTask> StudyState::ready_task() {
  if (stopping_) return std::nullopt;
  if (!ready_.empty()) {
    CellTask task = std::move(ready_.begin()->second);
    ready_.erase(ready_.begin());
    return task;
  }
  if (cursor_ == todo_.size()) return std::nullopt;
  CellTask task;
  task.cell = todo_[cursor_++];
  if (staged()) open_[task.cell] = OpenCell{{StageOutputs{0, {StagePayload()}}}, {false}, 1};
  return task;
}

std::optional<CellTask> StudyState::next() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    if (std::optional<CellTask> task = ready_task()) return task;
    if (stopping_ || open_.empty()) return std::nullopt;
    if (interrupt_requested()) {
      stop(StudyEnd::interrupted, StudyResult::kNoCell, "");
      lock.unlock();
      changed();
      return std::nullopt;
    }
    // Every task left waits for a stage being computed (here or on another rank).
    changed_.wait_for(lock, std::chrono::milliseconds(50));
  }
}

std::vector<CellTask> StudyState::take(std::size_t count) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<CellTask> tasks;
  while (tasks.size() < count) {
    std::optional<CellTask> task = ready_task();
    if (!task) break;
    tasks.push_back(std::move(*task));
  }
  return tasks;
}

bool StudyState::exhausted() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return cursor_ == todo_.size() && ready_.empty() && open_.empty();
}

std::size_t StudyState::done() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return result_.cells_done;
}

StudyEnd StudyState::end() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return result_.end;
}

void StudyState::finish(const CellTask& task, TaskResult result) {
  std::string record;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    finish_task(task, std::move(result), record);
  }
  if (!record.empty()) journal_->append(record);
  changed();
}

void StudyState::finish_task(const CellTask& task, TaskResult result, std::string& record) {
  CellResult cell{result.status, std::move(result.rows), std::move(result.message)};
  if (!staged()) return finish_cell(task.cell, std::move(cell), record);
  auto open = open_.find(task.cell);
  // A task of a cell that failed meanwhile, or a duplicate report: nothing to do.
  if (open == open_.end() || open->second.stages.back().stage != task.stage ||
      task.part >= open->second.received.size() || open->second.received[task.part])
    return;
  if (result.status == CellStatus::failed) return finish_cell(task.cell, std::move(cell), record);
  OpenCell& o = open->second;
  o.stages.back().parts[task.part] = std::move(result.output);
  o.received[task.part] = true;
  if (--o.missing == 0) advance(task.cell, o, record);
}

// The stage of `cell` is complete: its next stage's tasks join the ready ones, or its rows
// finish it.
void StudyState::advance(std::size_t cell, OpenCell& open, std::string& record) {
  CellPlan plan;
  try {
    plan = study_.advance(cell, open.stages);
  } catch (const std::bad_alloc&) {  // what() would say "std::bad_alloc"
    return finish_cell(cell, CellResult{CellStatus::failed, {}, "out of memory"}, record);
  } catch (const std::exception& error) {
    return finish_cell(cell, CellResult{CellStatus::failed, {}, error.what()}, record);
  }
  if (plan.tasks.empty())
    return finish_cell(cell, CellResult{CellStatus::done, std::move(plan.rows), ""}, record);
  open.stages.push_back(StageOutputs{plan.stage, std::vector<StagePayload>(plan.tasks.size())});
  open.received.assign(plan.tasks.size(), false);
  open.missing = plan.tasks.size();
  for (std::size_t part = 0; part < plan.tasks.size(); ++part) {
    const auto index = static_cast<std::uint32_t>(part);
    ready_.emplace(std::make_pair(cell, index),
                   CellTask{cell, plan.stage, index, std::move(plan.tasks[part])});
  }
  changed_.notify_all();
}

// Under the lock: the cell's result, and its journal record in `record`; a staged cell closes
// and its queued tasks go.
void StudyState::finish_cell(std::size_t cell, CellResult result, std::string& record) {
  CellResult& slot = result_.cells.at(cell);
  if (slot.status != CellStatus::pending) return;  // a duplicate report
  if (open_.erase(cell) > 0) {
    ready_.erase(ready_.lower_bound({cell, 0}), ready_.lower_bound({cell + 1, 0}));
    changed_.notify_all();
  }
  const bool failed = result.status == CellStatus::failed;
  // Under on_error = stop a failed cell is not journaled, so a rerun computes it again.
  if (journal_ && (!failed || on_error_ == OnError::record))
    record = Checkpoint::record(cell, result);
  slot = std::move(result);
  ++result_.cells_done;
  if (!failed) return;
  ++result_.cells_failed;
  if (on_error_ == OnError::stop) stop(StudyEnd::failed, cell, slot.message);
}

void StudyState::interrupted() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop(StudyEnd::interrupted, StudyResult::kNoCell, "");
  }
  changed();
}

void StudyState::fatal(const std::string& message) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop(StudyEnd::failed, StudyResult::kNoCell, message);
  }
  changed();
}

// The first reason to stop is kept; a failed cell with a lower index replaces a higher one, so
// the message names the first failing cell that was reached.
void StudyState::stop(StudyEnd end, std::size_t cell, const std::string& message) {
  const bool first = result_.end == StudyEnd::complete;
  const bool lower_cell = result_.end == StudyEnd::failed && end == StudyEnd::failed &&
                          result_.failed_cell != StudyResult::kNoCell && cell < result_.failed_cell;
  if (first || lower_cell) {
    result_.end = end;
    result_.failed_cell = cell;
    result_.message = message;
  }
  stopping_ = true;
  changed_.notify_all();
}

StudyResult StudyState::take_result() {
  if (journal_) journal_->sync();
  std::lock_guard<std::mutex> lock(mutex_);
  return std::move(result_);
}

}  // namespace hoplab::engine
