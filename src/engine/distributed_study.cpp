#include "distributed_study.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <map>
#include <thread>

#include "cell_codec.hpp"
#include "hoplab/core/interrupt.hpp"
#include "hoplab/engine/mpi.hpp"

namespace hoplab::engine {
namespace {

using cell_codec::ByteReader;
using cell_codec::ByteWriter;

// Message tags (mpi::kGoodbyeTag is 1).
enum Tag : int {
  kHello = 2,   // rank -> 0: u64 sequence, u64 fingerprint
  kReport = 3,  // rank -> 0: u32 tasks wanted, u8 final, u8 interrupted, text fatal error,
                //            u32 count, count x (task without input, cell result)
  kWork = 4,    // 0 -> rank: u8 no more tasks after these, u32 count, count x task
  kStop = 5,    // 0 -> rank: u8 abandon the cells being computed (Ctrl-C) or finish them
  kResult = 6,  // 0 -> rank: the study result
};

constexpr auto kPoll = std::chrono::milliseconds(1);

std::string rank_name(int rank) {
  return "MPI rank " + std::to_string(rank);
}

StudyResult failed_study(const std::string& message) {
  StudyResult result;
  result.end = StudyEnd::failed;
  result.failed_cell = StudyResult::kNoCell;
  result.message = message;
  return result;
}

// ---- rank 0 ----------------------------------------------------------------------------------

struct RankStatus {
  bool joined = false;       // said hello
  bool stop_sent = false;    // was told to stop
  bool final = false;        // sent its last report (or left)
  std::uint32_t wanted = 0;  // tasks asked for and not yet sent (none was ready)
};

class Leader {
 public:
  Leader(StudyState& state, const StudyTicket& ticket)
      : state_(state), ticket_(ticket), ranks_(static_cast<std::size_t>(mpi::size())) {}

  // Serves the ranks until they and the local workers (`local_done`) are done, then sends each
  // the result and returns it.
  StudyResult serve(const std::atomic<bool>& local_done) {
    for (;;) {
      while (std::optional<mpi::Message> message = mpi::receive()) handle(*message);
      if (state_.stopping()) send_stops();
      serve_wants();
      if (local_done && all_final()) break;
      std::this_thread::sleep_for(kPoll);
    }
    StudyResult result = state_.take_result();
    ByteWriter out;
    cell_codec::write_study(out, result);
    for (std::size_t r = 1; r < ranks_.size(); ++r)
      mpi::send(static_cast<int>(r), kResult, out.bytes());
    return result;
  }
  bool raised_interrupt() const { return raised_interrupt_; }

 private:
  bool all_final() const {
    for (std::size_t r = 1; r < ranks_.size(); ++r)
      if (!ranks_[r].final) return false;
    return true;
  }

  void send_stops() {
    ByteWriter out;
    out.u8(state_.end() == StudyEnd::interrupted ? 1 : 0);
    for (std::size_t r = 1; r < ranks_.size(); ++r) {
      RankStatus& rank = ranks_[r];
      if (!rank.joined || rank.stop_sent || rank.final) continue;
      mpi::send(static_cast<int>(r), kStop, out.bytes());
      rank.stop_sent = true;
    }
  }

  void handle(const mpi::Message& message) {
    RankStatus& rank = ranks_.at(static_cast<std::size_t>(message.source));
    ByteReader in(message.bytes);
    if (message.tag == mpi::kGoodbyeTag && !rank.final) {
      state_.fatal(rank_name(message.source) +
                   " ended its script without running this study (every rank must run the "
                   "same studies)");
      rank.joined = rank.final = true;
    } else if (message.tag == kHello) {
      rank.joined = true;
      const std::uint64_t sequence = in.u64(), fingerprint = in.u64();
      if (sequence != ticket_.sequence || fingerprint != ticket_.fingerprint)
        state_.fatal(rank_name(message.source) +
                     " runs another study than rank 0 here (its inputs differ, or its script "
                     "took another way); every rank must run the same studies");
    } else if (message.tag == kReport) {
      report(message.source, rank, in);
    }
  }

  void report(int source, RankStatus& rank, ByteReader& in) {
    const std::uint32_t wanted = in.u32();
    rank.final = in.u8() != 0;
    const bool interrupted = in.u8() != 0;
    const std::string fatal = in.text();
    const std::uint32_t count = in.u32();
    for (std::uint32_t i = 0; i < count; ++i) {
      const CellTask task = cell_codec::read_task(in);
      try {
        state_.finish(task, cell_codec::read_cell(in));
      } catch (const std::exception& error) {
        state_.fatal(error.what());
      }
    }
    if (interrupted && !state_.stopping()) {
      state_.interrupted();
      request_interrupt();  // rank 0's own workers stop too
      raised_interrupt_ = true;
    }
    if (!fatal.empty()) state_.fatal(rank_name(source) + ": " + fatal);
    // A report that asks for nothing (results only) leaves an earlier request standing.
    if (rank.final)
      rank.wanted = 0;
    else if (wanted > 0)
      rank.wanted = wanted;
  }

  // Sends the ranks that asked the tasks now ready; a rank whose tasks all wait for stages being
  // computed elsewhere is served when they come (or told there are no more).
  void serve_wants() {
    if (state_.stopping()) return;
    for (std::size_t r = 1; r < ranks_.size(); ++r) {
      RankStatus& rank = ranks_[r];
      if (rank.final || rank.wanted == 0) continue;
      const std::vector<CellTask> tasks = state_.take(rank.wanted);
      const bool exhausted = state_.exhausted();
      if (tasks.empty() && !exhausted) continue;
      ByteWriter out;
      out.u8(exhausted ? 1 : 0);
      cell_codec::write_tasks(out, tasks);
      mpi::send(static_cast<int>(r), kWork, out.bytes());
      rank.wanted = 0;
    }
  }

  StudyState& state_;
  StudyTicket ticket_;
  std::vector<RankStatus> ranks_;
  bool raised_interrupt_ = false;
};

// ---- the other ranks -------------------------------------------------------------------------

// The tasks rank 0 sent, for this rank's workers, and their results until they are reported.
class RemoteQueue final : public CellSource {
 public:
  explicit RemoteQueue(bool staged) : CellSource(staged) {}

  struct Outbox {
    std::vector<std::pair<CellTask, CellResult>> results;  // tasks without their input
    bool interrupted = false;
    std::string fatal;
  };

  std::optional<CellTask> next() override {
    std::unique_lock<std::mutex> lock(mutex_);
    arrived_.wait(lock, [&] { return !tasks_.empty() || no_more_ || stopped_; });
    if (stopped_ || tasks_.empty()) return std::nullopt;
    CellTask task = std::move(tasks_.front());
    tasks_.pop_front();
    started_[std::this_thread::get_id()] = Clock::now();
    return task;
  }
  void finish(const CellTask& task, CellResult result) override {
    std::lock_guard<std::mutex> lock(mutex_);
    outbox_.results.emplace_back(CellTask{task.cell, task.stage, task.part, {}}, std::move(result));
    const auto started = started_.find(std::this_thread::get_id());
    if (started == started_.end()) return;
    busy_ += std::chrono::duration<double>(Clock::now() - started->second).count();
    ++finished_;
  }
  // The mean time a task of this study took here (s); 0 before the first one.
  double mean_task_seconds() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return finished_ == 0 ? 0.0 : busy_ / static_cast<double>(finished_);
  }
  void interrupted() override {
    std::lock_guard<std::mutex> lock(mutex_);
    outbox_.interrupted = stopped_ = true;
    arrived_.notify_all();
  }
  void fatal(const std::string& message) override {
    std::lock_guard<std::mutex> lock(mutex_);
    outbox_.fatal = message;
    stopped_ = true;
    arrived_.notify_all();
  }

  void add(std::vector<CellTask> tasks, bool no_more) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (CellTask& task : tasks) tasks_.push_back(std::move(task));
    no_more_ = no_more_ || no_more;
    arrived_.notify_all();
  }
  void stop() {
    std::lock_guard<std::mutex> lock(mutex_);
    stopped_ = true;
    arrived_.notify_all();
  }
  std::size_t unstarted() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return tasks_.size();
  }
  bool closed() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return no_more_ || stopped_;
  }
  Outbox take_outbox() {
    std::lock_guard<std::mutex> lock(mutex_);
    Outbox out = std::move(outbox_);
    outbox_ = Outbox{};
    return out;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable arrived_;
  std::deque<CellTask> tasks_;
  using Clock = std::chrono::steady_clock;
  std::map<std::thread::id, Clock::time_point> started_;  // each worker's current task
  double busy_ = 0.0;                                     // s, in finished tasks
  std::size_t finished_ = 0;
  bool no_more_ = false, stopped_ = false;
  Outbox outbox_;
};

// How many tasks a rank asks for, and when: enough for about 50 ms of work per worker, so that
// short tasks (a SLIP cell takes a millisecond) do not wait for messages, asked for when the
// queue would run dry within about 5 ms. Longer tasks are asked for one per worker when the
// queue is empty, so that no long task waits behind another on this rank while another rank
// has nothing to do. Before the first task has finished: one per worker.
struct Demand {
  std::size_t batch = 1;  // tasks per request
  std::size_t low = 0;    // ask when no more than this many are waiting
};

Demand demand_for(double mean_task_seconds, std::size_t workers) {
  if (mean_task_seconds <= 0) return {workers, 0};
  const double per_worker = std::clamp(std::ceil(0.05 / mean_task_seconds), 1.0, 1000.0);
  const double low = std::floor(0.005 / mean_task_seconds) * static_cast<double>(workers);
  return {workers * static_cast<std::size_t>(per_worker), static_cast<std::size_t>(low)};
}

class Follower {
 public:
  Follower(RemoteQueue& queue, int workers, const StudyTicket& ticket)
      : queue_(queue), workers_(static_cast<std::size_t>(workers)), ticket_(ticket) {}

  // Talks to rank 0 until it sends the result (`pool_done`: this rank's workers have stopped).
  StudyResult serve(const std::atomic<bool>& pool_done) {
    ByteWriter hello;
    hello.u64(ticket_.sequence);
    hello.u64(ticket_.fingerprint);
    mpi::send(0, kHello, hello.bytes());
    for (;;) {
      while (std::optional<mpi::Message> message = mpi::receive()) {
        if (message->tag == kResult) {
          ByteReader in(message->bytes);
          return cell_codec::read_study(in);
        }
        if (message->tag == mpi::kGoodbyeTag) return leader_left();
        take(*message);
      }
      if (!final_sent_) report(pool_done);
      std::this_thread::sleep_for(kPoll);
    }
  }
  bool raised_interrupt() const { return raised_interrupt_; }

 private:
  void take(const mpi::Message& message) {
    ByteReader in(message.bytes);
    if (message.tag == kWork) {
      const bool no_more = in.u8() != 0;
      queue_.add(cell_codec::read_tasks(in), no_more);
      asked_ = false;
    } else if (message.tag == kStop) {
      const bool abandon = in.u8() != 0;
      queue_.stop();
      if (abandon) {
        request_interrupt();  // the cells being computed stop where they poll for Ctrl-C
        raised_interrupt_ = true;
      }
    }
  }

  void report(const std::atomic<bool>& pool_done) {
    const bool done = pool_done;  // read before the outbox, so a final report holds every cell
    RemoteQueue::Outbox out = queue_.take_outbox();
    const std::size_t unstarted = queue_.unstarted();
    const Demand demand = demand_for(queue_.mean_task_seconds(), workers_);
    const bool want_more = !done && !asked_ && !queue_.closed() && unstarted <= demand.low;
    if (!done && !want_more && out.results.empty() && !out.interrupted && out.fatal.empty()) return;
    ByteWriter message;
    message.u32(want_more ? static_cast<std::uint32_t>(demand.batch) : 0);
    message.u8(done ? 1 : 0);
    message.u8(out.interrupted ? 1 : 0);
    message.text(out.fatal);
    message.u32(static_cast<std::uint32_t>(out.results.size()));
    for (const auto& [task, result] : out.results) {
      cell_codec::write_task(message, task);
      cell_codec::write_cell(message, result);
    }
    mpi::send(0, kReport, message.bytes());
    asked_ = asked_ || want_more;
    final_sent_ = done;
  }

  StudyResult leader_left() {
    queue_.stop();
    return failed_study(
        "MPI rank 0 ended its script without running this study (every rank must run the same "
        "studies)");
  }

  RemoteQueue& queue_;
  std::size_t workers_;
  StudyTicket ticket_;
  bool asked_ = false, final_sent_ = false, raised_interrupt_ = false;
};

void wait_for(const std::atomic<bool>& flag, const std::function<void()>& tick) {
  while (!flag) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (tick) tick();
  }
}

}  // namespace

StudyResult lead_study(const Study& study, StudyState& state, int workers,
                       const StudyTicket& ticket, const std::function<void()>& tick) {
  Leader leader(state, ticket);
  std::atomic<bool> local_done{false}, served{false};
  StudyResult result;
  std::thread dispatcher([&] {
    try {
      result = leader.serve(local_done);
    } catch (const std::exception& error) {  // MPI failed: the job cannot go on
      state.fatal(std::string("MPI: ") + error.what());
      wait_for(local_done, {});
      result = state.take_result();
    }
    served = true;
  });
  compute_cells(study, state, workers, tick);
  local_done = true;
  wait_for(served, tick);  // the other ranks may still be computing: the progress goes on
  dispatcher.join();
  if (leader.raised_interrupt()) clear_interrupt();
  return result;
}

StudyResult join_study(const Study& study, int workers, const StudyTicket& ticket) {
  RemoteQueue queue(static_cast<bool>(study.advance));
  Follower follower(queue, workers, ticket);
  std::atomic<bool> pool_done{false};
  StudyResult result;
  std::thread dispatcher([&] {
    try {
      result = follower.serve(pool_done);
    } catch (const std::exception& error) {
      queue.stop();
      result = failed_study(std::string("MPI: ") + error.what());
    }
  });
  compute_cells(study, queue, workers, {});
  pool_done = true;
  dispatcher.join();
  if (follower.raised_interrupt()) clear_interrupt();
  return result;
}

}  // namespace hoplab::engine
