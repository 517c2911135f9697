#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

#include "analysis_detail.hpp"
#include "hoplab/core/errors.hpp"
#include "hoplab/core/interrupt.hpp"

namespace hoplab {

StabilityMap stability_map(const StepModel& model, const StabilityMapSpec& spec,
                           const Terrain& terrain) {
  analysis_detail::check_scan(spec.E, "alpha_min", spec.alpha_min, "alpha_max", spec.alpha_max,
                              spec.n_alpha);
  analysis_detail::check_scan(spec.E, "k_min", spec.k_min, "k_max", spec.k_max, spec.n_k);
  require_positive("k_min", spec.k_min);
  for (double alpha : {spec.alpha_min, spec.alpha_max}) {
    StepCommand probe;
    probe.alpha = alpha;
    analysis_detail::check_command(probe);
  }
  if (spec.threads < 0) throw InputError("threads", ">= 0", std::to_string(spec.threads));

  StabilityMap map;
  for (int i = 0; i < spec.n_alpha; ++i)
    map.alpha.push_back(spec.alpha_min +
                        (spec.alpha_max - spec.alpha_min) * i / (spec.n_alpha - 1));
  for (int i = 0; i < spec.n_k; ++i)
    map.k.push_back(spec.k_min + (spec.k_max - spec.k_min) * i / (spec.n_k - 1));
  const std::size_t cells = map.alpha.size() * map.k.size();
  map.cells.resize(cells);

  // Each cell is computed alone by one thread with its own model copy, so the result does not
  // depend on the thread count or the scheduling.
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&] {
    try {
      std::unique_ptr<StepModel> own = model.clone();
      for (std::size_t cell = next++; cell < cells && !stop; cell = next++) {
        poll_interrupt();
        StepCommand command;
        command.alpha = map.alpha[cell / map.k.size()];
        command.k = map.k[cell % map.k.size()];
        map.cells[cell] =
            fixed_points(*own, command, spec.E, spec.y_min, spec.y_max, spec.n_heights, terrain);
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      stop = true;
    }
  };
  unsigned threads = spec.threads > 0 ? spec.threads : std::thread::hardware_concurrency();
  if (!terrain.thread_safe() || !model.thread_safe() || threads == 0) threads = 1;
  threads = std::min<unsigned>(threads, cells);
  std::vector<std::thread> pool;
  for (unsigned i = 1; i < threads; ++i) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return map;
}

}  // namespace hoplab
