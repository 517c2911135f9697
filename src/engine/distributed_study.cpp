#include "distributed_study.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <map>
#include <thread>

#include "cell_codec.hpp"
#include "hoplab/core/interrupt.hpp"
#include "hoplab/engine/mpi.hpp"
#include "messages.hpp"

namespace hoplab::engine {
namespace {

using namespace messages;

// Wakes a dispatcher blocked in mpi::wait() from another thread, with one message however
// many threads have news before the dispatcher reads it.
class Doorbell {
 public:
  void ring() {
    if (!pending_.exchange(true)) mpi::wake(kWake);
  }
  void answered() { pending_ = false; }  // the dispatcher reads the news after this

 private:
  std::atomic<bool> pending_{false};
};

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
  bool left = false;         // ended its script (its goodbye came)
  std::uint32_t wanted = 0;  // tasks asked for and not yet sent (none was ready)
};

class Leader {
 public:
  Leader(StudyState& state, const StudyTicket& ticket)
      : state_(state), ticket_(ticket), ranks_(static_cast<std::size_t>(mpi::size())) {}

  Doorbell& doorbell() { return doorbell_; }

  // Serves the ranks until they and the local workers (`local_done`) are done, then gives each
  // the result and returns it. Sleeps in mpi::wait() between messages: the ranks' and the
  // doorbell's (a local task finished, the study stops, the local workers are done).
  StudyResult serve(const std::atomic<bool>& local_done) {
    for (;;) {
      if (state_.stopping()) send_stops();
      serve_wants();
      if (local_done && all_final()) break;
      handle(mpi::wait());
    }
    StudyResult result = state_.take_result();
    give_result(result);
    return result;
  }
  bool raised_interrupt() const { return raised_interrupt_; }

 private:
  bool all_final() const {
    for (std::size_t r = 1; r < ranks_.size(); ++r)
      if (!ranks_[r].final) return false;
    return true;
  }

  // By broadcast when every rank took part to the end; else to those that did, each its own.
  void give_result(const StudyResult& result) {
    ByteWriter out;
    cell_codec::write_study(out, result);
    std::string bytes = out.take();
    bool everyone = true;
    for (std::size_t r = 1; r < ranks_.size(); ++r) everyone = everyone && !ranks_[r].left;
    Done done{everyone, everyone ? std::string() : bytes};
    const std::string notice = encode(done);
    for (std::size_t r = 1; r < ranks_.size(); ++r)
      if (!ranks_[r].left) mpi::send(static_cast<int>(r), kDone, notice);
    if (everyone) mpi::broadcast(bytes);
  }

  void send_stops() {
    const std::string stop = encode(Stop{state_.end() == StudyEnd::interrupted});
    for (std::size_t r = 1; r < ranks_.size(); ++r) {
      RankStatus& rank = ranks_[r];
      if (!rank.joined || rank.stop_sent || rank.final) continue;
      mpi::send(static_cast<int>(r), kStop, stop);
      rank.stop_sent = true;
    }
  }

  void handle(const mpi::Message& message) {
    if (message.tag == kWake) return doorbell_.answered();
    RankStatus& rank = ranks_.at(static_cast<std::size_t>(message.source));
    if (message.tag == mpi::kGoodbyeTag && !rank.final) {
      state_.fatal(rank_name(message.source) +
                   " ended its script without running this study (every rank must run the "
                   "same studies)");
      rank.joined = rank.final = rank.left = true;
    } else if (message.tag == kHello) {
      rank.joined = true;
      const Hello hello = decode_hello(message.bytes);
      if (hello.sequence != ticket_.sequence || hello.fingerprint != ticket_.fingerprint)
        state_.fatal(rank_name(message.source) +
                     " runs another study than rank 0 here (its inputs differ, or its script "
                     "took another way); every rank must run the same studies");
    } else if (message.tag == kReport) {
      report(message.source, rank, decode_report(message.bytes));
    }
  }

  void report(int source, RankStatus& rank, Report message) {
    rank.final = message.final;
    for (Finished& finished : message.results) {
      try {
        state_.finish(finished.task, std::move(finished.result));
      } catch (const std::exception& error) {
        state_.fatal(error.what());
      }
    }
    if (message.interrupted && !state_.stopping()) {
      state_.interrupted();
      request_interrupt();  // rank 0's own workers stop too
      raised_interrupt_ = true;
    }
    if (!message.fatal.empty()) state_.fatal(rank_name(source) + ": " + message.fatal);
    // A report that asks for nothing (results only) leaves an earlier request standing.
    if (rank.final)
      rank.wanted = 0;
    else if (message.wanted > 0)
      rank.wanted = message.wanted;
  }

  // Sends the ranks that asked the tasks now ready; a rank whose tasks all wait for stages being
  // computed elsewhere is served when they come (or told there are no more).
  void serve_wants() {
    if (state_.stopping()) return;
    for (std::size_t r = 1; r < ranks_.size(); ++r) {
      RankStatus& rank = ranks_[r];
      if (rank.final || rank.wanted == 0) continue;
      Work work;
      work.tasks = state_.take(rank.wanted);
      work.no_more = state_.exhausted();
      if (work.tasks.empty() && !work.no_more) continue;
      mpi::send(static_cast<int>(r), kWork, encode(work));
      rank.wanted = 0;
    }
  }

  StudyState& state_;
  StudyTicket ticket_;
  std::vector<RankStatus> ranks_;
  Doorbell doorbell_;
  bool raised_interrupt_ = false;
};

// ---- the other ranks -------------------------------------------------------------------------

// The tasks rank 0 sent, for this rank's workers, and their results until they are reported;
// whatever a worker leaves here rings the dispatcher's doorbell.
class RemoteQueue final : public CellSource {
 public:
  RemoteQueue(bool staged, Doorbell& doorbell) : CellSource(staged), doorbell_(doorbell) {}

  struct Outbox {
    std::vector<Finished> results;  // tasks without their input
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
  void finish(const CellTask& task, TaskResult result) override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      outbox_.results.push_back(
          {CellTask{task.cell, task.stage, task.part, {}}, std::move(result)});
      const auto started = started_.find(std::this_thread::get_id());
      if (started != started_.end()) {
        busy_ += std::chrono::duration<double>(Clock::now() - started->second).count();
        ++finished_;
      }
    }
    doorbell_.ring();
  }
  // The mean time a task of this study took here (s); 0 before the first one.
  double mean_task_seconds() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return finished_ == 0 ? 0.0 : busy_ / static_cast<double>(finished_);
  }
  void interrupted() override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      outbox_.interrupted = stopped_ = true;
      arrived_.notify_all();
    }
    doorbell_.ring();
  }
  void fatal(const std::string& message) override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      outbox_.fatal = message;
      stopped_ = true;
      arrived_.notify_all();
    }
    doorbell_.ring();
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
  Doorbell& doorbell_;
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
  Follower(RemoteQueue& queue, Doorbell& doorbell, int workers, const StudyTicket& ticket)
      : queue_(queue),
        doorbell_(doorbell),
        workers_(static_cast<std::size_t>(workers)),
        ticket_(ticket) {}

  // Talks to rank 0 until the study is done (`pool_done`: this rank's workers have stopped),
  // sleeping in mpi::wait() between messages: rank 0's and the doorbell's.
  StudyResult serve(const std::atomic<bool>& pool_done) {
    mpi::send(0, kHello, encode(Hello{ticket_.sequence, ticket_.fingerprint}));
    for (;;) {
      if (!final_sent_) report(pool_done);
      const mpi::Message message = mpi::wait();
      if (message.tag == kDone) return result(decode_done(message.bytes));
      if (message.tag == mpi::kGoodbyeTag) return leader_left();
      take(message);
    }
  }
  bool raised_interrupt() const { return raised_interrupt_; }

 private:
  static StudyResult result(Done done) {
    if (done.broadcast) mpi::broadcast(done.result);
    ByteReader in(done.result);
    return cell_codec::read_study(in);
  }

  void take(const mpi::Message& message) {
    if (message.tag == kWake) {
      doorbell_.answered();
    } else if (message.tag == kWork) {
      Work work = decode_work(message.bytes);
      queue_.add(std::move(work.tasks), work.no_more);
      asked_ = false;
    } else if (message.tag == kStop) {
      queue_.stop();
      if (decode_stop(message.bytes).abandon) {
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
    Report message;
    message.wanted = want_more ? static_cast<std::uint32_t>(demand.batch) : 0;
    message.final = done;
    message.interrupted = out.interrupted;
    message.fatal = std::move(out.fatal);
    message.results = std::move(out.results);
    mpi::send(0, kReport, encode(message));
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
  Doorbell& doorbell_;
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
  state.on_change([&leader] { leader.doorbell().ring(); });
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
  leader.doorbell().ring();
  wait_for(served, tick);  // the other ranks may still be computing: the progress goes on
  dispatcher.join();
  if (leader.raised_interrupt()) clear_interrupt();
  return result;
}

StudyResult join_study(const Study& study, int workers, const StudyTicket& ticket) {
  Doorbell doorbell;
  RemoteQueue queue(static_cast<bool>(study.advance), doorbell);
  Follower follower(queue, doorbell, workers, ticket);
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
  doorbell.ring();
  dispatcher.join();
  if (follower.raised_interrupt()) clear_interrupt();
  return result;
}

}  // namespace hoplab::engine
