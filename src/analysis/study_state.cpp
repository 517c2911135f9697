#include "study_state.hpp"

namespace hoplab::engine {

StudyState::StudyState(const Study& study, OnError on_error, Checkpoint* journal)
    : on_error_(on_error), journal_(journal), total_(study.cells) {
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

std::optional<std::size_t> StudyState::next() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (stopping_ || cursor_ == todo_.size()) return std::nullopt;
  return todo_[cursor_++];
}

std::vector<std::size_t> StudyState::take(std::size_t count) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::size_t> cells;
  while (!stopping_ && cells.size() < count && cursor_ < todo_.size())
    cells.push_back(todo_[cursor_++]);
  return cells;
}

bool StudyState::exhausted() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return cursor_ == todo_.size();
}

std::size_t StudyState::done() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return result_.cells_done;
}

StudyEnd StudyState::end() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return result_.end;
}

void StudyState::finish(std::size_t cell, CellResult result) {
  std::lock_guard<std::mutex> lock(mutex_);
  CellResult& slot = result_.cells.at(cell);
  if (slot.status != CellStatus::pending) return;  // a duplicate report
  const bool failed = result.status == CellStatus::failed;
  // Under on_error = stop a failed cell is not journaled, so a rerun computes it again.
  if (journal_ && (!failed || on_error_ == OnError::record)) journal_->append(cell, result);
  slot = std::move(result);
  ++result_.cells_done;
  if (!failed) return;
  ++result_.cells_failed;
  if (on_error_ == OnError::stop) stop(StudyEnd::failed, cell, slot.message);
}

void StudyState::interrupted(std::size_t) {
  std::lock_guard<std::mutex> lock(mutex_);
  stop(StudyEnd::interrupted, StudyResult::kNoCell, "");
}

void StudyState::stop_interrupted() {
  interrupted(0);
}

void StudyState::fatal(const std::string& message) {
  std::lock_guard<std::mutex> lock(mutex_);
  stop(StudyEnd::failed, StudyResult::kNoCell, message);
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
}

StudyResult StudyState::take_result() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (journal_) journal_->sync();
  return std::move(result_);
}

}  // namespace hoplab::engine
