#include "hoplab/analysis/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/interrupt.hpp"

namespace hoplab {
namespace {

void check_list(const char* name, const std::vector<double>& values, double lower, bool open_lower,
                double upper, const std::string& rule) {
  if (values.empty()) throw InputError(name, "a non-empty list", "an empty one");
  for (std::size_t i = 0; i < values.size(); ++i) {
    double v = values[i];
    bool inside = std::isfinite(v) && (open_lower ? v > lower : v >= lower) && v < upper;
    if (!inside)
      throw InputError(std::string(name) + "[" + std::to_string(i + 1) + "]", rule,
                       format_number(v));
  }
}

void check_spec(const SweepSpec& spec) {
  if (spec.variants.empty()) throw InputError("model", "a hopping model", "none");
  for (const SweepVariant& variant : spec.variants)
    if (!variant.model) throw InputError("model", "a hopping model", "null");
  check_list("alpha", spec.alpha, -M_PI / 2, true, M_PI / 2, "in (-pi/2, pi/2) rad");
  check_list("k", spec.k, 0.0, true, INFINITY, "a finite number > 0 (N/m)");
  check_list("E", spec.E, 0.0, true, INFINITY, "a finite number > 0 (J)");
  if (!std::isfinite(spec.y_min) || !std::isfinite(spec.y_max) || spec.y_min >= spec.y_max)
    throw InputError("y", "an ascending range of finite heights (m)",
                     "[" + format_number(spec.y_min) + ", " + format_number(spec.y_max) + "]");
  if (spec.n_heights < 2)
    throw InputError("y", "at least 2 heights", std::to_string(spec.n_heights));
  if (spec.max_iterations < 1)
    throw InputError("max_iterations", ">= 1", std::to_string(spec.max_iterations));
  if (spec.threads < 0) throw InputError("threads", ">= 0", std::to_string(spec.threads));
  // In doubles: the product of four list lengths can overflow std::size_t.
  const double cells = double(spec.variants.size()) * double(spec.alpha.size()) *
                       double(spec.k.size()) * double(spec.E.size());
  if (cells > double(kMaxSweepCells)) {
    char count[64];
    std::snprintf(count, sizeof count, "%.0f", cells);
    throw InputError("alpha x k x E", "at most " + std::to_string(kMaxSweepCells) + " cells",
                     std::string(count) + " (" + std::to_string(spec.variants.size()) +
                         " models x " + std::to_string(spec.alpha.size()) + " x " +
                         std::to_string(spec.k.size()) + " x " + std::to_string(spec.E.size()) +
                         ")");
  }
}

// Fixed points and basins of one cell; heights above the energy level are not scanned.
void compute_cell(StepModel& model, const SweepSpec& spec, const Terrain& terrain,
                  SweepCell& cell) {
  StepCommand command;
  command.alpha = spec.alpha[cell.alpha];
  command.k = spec.k[cell.k];
  const double E = spec.E[cell.E];
  const double spacing = (spec.y_max - spec.y_min) / (spec.n_heights - 1);
  const double y_top = E / (model.mass() * model.gravity());
  int n = spec.n_heights;
  double y_max = spec.y_max;
  if (y_top < spec.y_max) {
    n = static_cast<int>(std::floor((y_top - spec.y_min) / spacing)) + 1;
    while (n >= 2 && spec.y_min + spacing * (n - 1) > y_top) --n;
    y_max = spec.y_min + spacing * (n - 1);
  }
  if (n >= 2) {
    cell.fixed_points = fixed_points(model, command, E, spec.y_min, y_max, n, terrain);
    cell.basins = basin(model, command, E, cell.fixed_points, spec.y_min, y_max, n, terrain,
                        spec.max_iterations);
  }
  cell.done = true;
}

// The cell list, variant-major; Ctrl-C is polled while it is built (millions of cells take
// seconds).
std::vector<SweepCell> cell_list(const SweepSpec& spec) {
  std::vector<SweepCell> cells;
  cells.reserve(spec.variants.size() * spec.alpha.size() * spec.k.size() * spec.E.size());
  for (std::size_t v = 0; v < spec.variants.size(); ++v)
    for (std::size_t a = 0; a < spec.alpha.size(); ++a)
      for (std::size_t k = 0; k < spec.k.size(); ++k) {
        poll_interrupt();
        for (std::size_t e = 0; e < spec.E.size(); ++e) {
          SweepCell cell;
          cell.variant = v;
          cell.alpha = a;
          cell.k = k;
          cell.E = e;
          cells.push_back(cell);
        }
      }
  return cells;
}

}  // namespace

SweepResult sweep(const SweepSpec& spec, const Terrain& terrain, const SweepProgress& progress) {
  check_spec(spec);
  SweepResult result;
  result.cells = cell_list(spec);
  const std::size_t total = result.cells.size();

  // Workers take cells in turn, each with its own copy of the cell's model, so no result depends
  // on the thread count or the scheduling. The calling thread only reports progress.
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::atomic<bool> stop{false};
  std::atomic<bool> interrupted{false};
  std::exception_ptr error;
  std::mutex mutex;
  std::condition_variable finished;
  std::size_t running = 0;
  // `between_cells` runs after each cell on the working thread (the calling thread reports
  // progress there when it does the work itself).
  auto work = [&](const std::function<void()>& between_cells) {
    try {
      std::vector<std::unique_ptr<StepModel>> models(spec.variants.size());
      for (std::size_t cell = next++; cell < total && !stop; cell = next++) {
        if (interrupt_requested()) throw Interrupted();
        SweepCell& c = result.cells[cell];
        if (!models[c.variant]) models[c.variant] = spec.variants[c.variant].model->clone();
        compute_cell(*models[c.variant], spec, terrain, c);
        ++done;
        if (between_cells) between_cells();
      }
    } catch (const Interrupted&) {
      interrupted = true;
      stop = true;
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      if (!error) error = std::current_exception();
      stop = true;
    }
    std::lock_guard<std::mutex> lock(mutex);
    --running;
    finished.notify_all();
  };

  unsigned threads = spec.threads > 0 ? static_cast<unsigned>(spec.threads)
                                      : std::max(1u, std::thread::hardware_concurrency());
  bool models_thread_safe = true;
  for (const SweepVariant& variant : spec.variants)
    models_thread_safe = models_thread_safe && variant.model->thread_safe();
  if (!terrain.thread_safe() || !models_thread_safe) threads = 1;
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, total));
  std::vector<std::thread> pool;
  if (threads <= 1) {
    // One thread: the calling thread works, so a terrain or model that must stay on it (a Lua
    // function) can, and reports progress between cells.
    auto last = std::chrono::steady_clock::now();
    running = 1;
    work([&] {
      const auto now = std::chrono::steady_clock::now();
      if (progress && now - last > std::chrono::milliseconds(100)) {
        progress(done, total);
        last = now;
      }
    });
  } else {
    std::unique_lock<std::mutex> lock(mutex);
    running = threads;
    for (unsigned i = 0; i < threads; ++i) pool.emplace_back(work, std::function<void()>());
    while (running > 0) {
      finished.wait_for(lock, std::chrono::milliseconds(100), [&] { return running == 0; });
      if (progress && running > 0) {
        lock.unlock();
        progress(done, total);
        lock.lock();
      }
    }
  }
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  result.cells_done = done;
  result.complete = !interrupted && done == total;
  if (progress) progress(done, total);
  return result;
}

Trace sweep_trace(const SweepSpec& spec, const SweepResult& result) {
  std::vector<std::string> names = {
      "alpha",         "k",      "E", "y", "vx", "slope", "stable", "basin_lower", "basin_upper",
      "basin_measure", "n_fixed"};
  std::vector<std::string> units = {"rad", "N/m", "J", "m", "m/s", "", "", "m", "m", "m", ""};
  const bool labelled = !spec.variant_column.empty();
  if (labelled) {
    names.insert(names.begin(), spec.variant_column);
    units.insert(units.begin(), "");
  }
  Trace trace(names, units);
  std::vector<double> row;
  auto push = [&](const SweepCell& cell, std::initializer_list<double> values) {
    row.clear();
    if (labelled) row.push_back(spec.variants[cell.variant].label);
    row.insert(row.end(), {spec.alpha[cell.alpha], spec.k[cell.k], spec.E[cell.E]});
    row.insert(row.end(), values);
    trace.push(row);
  };
  for (const SweepCell& cell : result.cells) {
    if (!cell.done) continue;
    const double count = static_cast<double>(cell.fixed_points.size());
    if (cell.fixed_points.empty()) push(cell, {NAN, NAN, NAN, NAN, NAN, NAN, NAN, 0.0});
    for (const FixedPoint& p : cell.fixed_points) {
      auto basin = std::find_if(cell.basins.begin(), cell.basins.end(),
                                [&](const BasinInterval& b) { return b.fixed_point.y == p.y; });
      bool has_basin = basin != cell.basins.end();
      push(cell, {p.y, p.vx, p.slope, p.stable ? 1.0 : 0.0, has_basin ? basin->lower : NAN,
                  has_basin ? basin->upper : NAN, has_basin ? basin->measure : NAN, count});
    }
  }
  trace.metadata()["complete"] = result.complete;
  trace.metadata()["cells_done"] = result.cells_done;
  trace.metadata()["cells_total"] = result.cells.size();
  nlohmann::json models = nlohmann::json::array();
  for (const SweepVariant& variant : spec.variants) models.push_back(variant.model->parameters());
  trace.metadata()["model"] = spec.variants.size() == 1 ? models.front() : models;
  return trace;
}

}  // namespace hoplab
