// The worker pool of one process: each worker makes its own CellWorker (its own model copies)
// and computes tasks from the source until it has none.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <new>
#include <system_error>
#include <thread>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/interrupt.hpp"
#include "study_state.hpp"

namespace hoplab::engine {
namespace {

const char* const kOutOfMemory = "out of memory";

TaskResult compute_one(const Study& study, std::unique_ptr<CellWorker>& worker,
                       const CellTask& task, bool staged) {
  TaskResult result;
  try {
    if (!worker) worker = study.make_worker();
    if (staged)
      result.output = worker->compute_task(task);
    else
      result.rows = worker->compute(task.cell);
    result.status = CellStatus::done;
  } catch (const Interrupted&) {
    throw;
  } catch (const std::bad_alloc&) {  // what() is "std::bad_alloc"
    result.status = CellStatus::failed;
    result.message = kOutOfMemory;
  } catch (const std::exception& error) {
    result.status = CellStatus::failed;
    result.message = error.what();
  } catch (...) {
    result.status = CellStatus::failed;
    result.message = "an exception that is not a std::exception";
  }
  return result;
}

void run_worker(const Study& study, CellSource& source, const std::function<void()>& tick) {
  std::unique_ptr<CellWorker> worker;
  while (std::optional<CellTask> task = source.next()) {
    if (interrupt_requested()) return source.interrupted();
    TaskResult result;
    try {
      result = compute_one(study, worker, *task, source.staged());
    } catch (const Interrupted&) {
      return source.interrupted();
    }
    try {
      source.finish(*task, std::move(result));
    } catch (const std::bad_alloc&) {  // storing the rows ran out: what() is "std::bad_alloc"
      return source.fatal(kOutOfMemory);
    } catch (const std::exception& error) {
      return source.fatal(error.what());
    }
    if (tick) tick();
  }
}

// A worker thread's whole life: nothing it throws may leave the thread (that would terminate the
// process), so what escapes run_worker (memory running out while taking a task or reporting one)
// is only flagged, for the calling thread to report once the workers have let go of theirs.
void run_pool_worker(const Study& study, CellSource& source, std::atomic<bool>& lost) noexcept {
  try {
    run_worker(study, source, {});
  } catch (...) {
    lost.store(true);
  }
}

}  // namespace

void compute_cells(const Study& study, CellSource& source, int workers,
                   const std::function<void()>& tick) {
  if (!study.thread_safe || workers <= 1) return run_worker(study, source, tick);
  std::mutex mutex;
  std::condition_variable finished;
  int running = 0;
  std::atomic<bool> lost{false};  // a worker thread ended by an exception (out of memory)
  std::vector<std::thread> pool;
  for (int i = 0; i < workers; ++i) {
    try {
      std::lock_guard<std::mutex> lock(mutex);
      if (pool.empty()) pool.reserve(static_cast<std::size_t>(workers));
      pool.emplace_back([&] {
        run_pool_worker(study, source, lost);
        std::lock_guard<std::mutex> done(mutex);
        --running;
        finished.notify_all();
      });
      ++running;
    } catch (const std::exception&) {  // std::system_error, std::bad_alloc
      break;                           // no more threads to be had: work with those there are
    }
  }
  if (pool.empty()) return run_worker(study, source, tick);
  std::unique_lock<std::mutex> lock(mutex);
  while (running > 0) {
    finished.wait_for(lock, std::chrono::milliseconds(100), [&] { return running == 0; });
    if (running > 0 && tick) {
      lock.unlock();
      tick();
      lock.lock();
    }
  }
  lock.unlock();
  for (std::thread& thread : pool) thread.join();
  if (lost.load()) source.fatal(kOutOfMemory);
}

}  // namespace hoplab::engine
