// The worker pool of one process: each worker makes its own CellWorker (its own model copies)
// and computes tasks from the source until it has none.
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
    result.message = "out of memory";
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
    } catch (const std::exception& error) {
      return source.fatal(error.what());
    }
    if (tick) tick();
  }
}

}  // namespace

void compute_cells(const Study& study, CellSource& source, int workers,
                   const std::function<void()>& tick) {
  if (!study.thread_safe || workers <= 1) return run_worker(study, source, tick);
  std::mutex mutex;
  std::condition_variable finished;
  int running = 0;
  std::vector<std::thread> pool;
  for (int i = 0; i < workers; ++i) {
    try {
      std::lock_guard<std::mutex> lock(mutex);
      pool.emplace_back([&] {
        run_worker(study, source, {});
        std::lock_guard<std::mutex> done(mutex);
        --running;
        finished.notify_all();
      });
      ++running;
    } catch (const std::system_error&) {
      break;  // no more threads to be had: work with those there are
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
}

}  // namespace hoplab::engine
