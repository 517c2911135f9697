#pragma once
// Parameter sweeps of the apex return map (paper Fig. 3): over lists of angles of attack alpha,
// stiffnesses k and energy levels E, and over one or more models (e.g. the two knee directions of
// a SLIPic leg), every cell's fixed points with slope and stability, and the basin of attraction
// of each stable one. Cells run on every core; each is computed alone from its own model copy,
// so the result is the same for any thread count. Ctrl-C (poll_interrupt) stops the sweep and
// keeps the cells done.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "hoplab/analysis/return_map.hpp"
#include "hoplab/core/terrain.hpp"
#include "hoplab/core/trace.hpp"
#include "hoplab/model/step_model.hpp"

namespace hoplab {

// One model of a sweep, with the value its rows carry in SweepSpec::variant_column.
struct SweepVariant {
  const StepModel* model = nullptr;
  double label = 0.0;
};

struct SweepSpec {
  std::vector<SweepVariant> variants;  // at least one
  std::string variant_column;          // e.g. "knee"; empty: no such column
  std::vector<double> alpha;           // rad, each in (-pi/2, pi/2)
  std::vector<double> k;               // N/m, each > 0
  std::vector<double> E;               // J
  // Apex heights scanned for fixed points and basins: n_heights evenly spaced in
  // [y_min, y_max]. A cell whose energy cannot reach y_max (E < m g y_max) scans
  // [y_min, E / (m g)] at the same spacing; a cell that cannot reach y_min has no fixed point.
  double y_min = 0.0, y_max = 0.0;
  int n_heights = 200;
  int max_iterations = 1000;  // basin: iterations for an apex to return
  int threads = 0;  // 0: every core; one thread when the terrain or a model is not thread_safe()
};

// Most cells one sweep takes (models x alpha x k x E): about 90 MB of cell list, and days of
// work at a few milliseconds a cell. More is an InputError naming the count.
inline constexpr std::size_t kMaxSweepCells = 1'000'000;

// A cell: indices into the spec's lists.
struct SweepCell {
  std::size_t variant = 0, alpha = 0, k = 0, E = 0;
  bool done = false;                     // false when the sweep stopped before this cell
  std::vector<FixedPoint> fixed_points;  // ascending y
  std::vector<BasinInterval> basins;     // one per stable fixed point, ascending y
};

struct SweepResult {
  std::vector<SweepCell> cells;  // variant-major, then alpha, k, E (E fastest)
  std::size_t cells_done = 0;
  bool complete = false;  // false when Ctrl-C stopped the sweep
};

// Called from the calling thread only, about ten times a second and once at the end.
using SweepProgress = std::function<void(std::size_t cells_done, std::size_t cells_total)>;

// Runs the sweep. InputError(...) for an empty list, a value out of range, more than
// kMaxSweepCells cells, a bad height scan or thread count. An interrupt (Ctrl-C) stops it with
// complete = false; the cells being computed then are not done. An interrupt while the cell list
// is being built, before any cell runs, throws Interrupted. Other errors in a cell are rethrown.
SweepResult sweep(const SweepSpec& spec, const Terrain& terrain,
                  const SweepProgress& progress = {});

// One row per fixed point of each done cell, in cell order; a done cell without fixed points
// gives one row with NaN in y .. basin_measure and n_fixed = 0. Columns (units):
//   [variant_column] alpha (rad), k (N/m), E (J), y (m), vx (m/s), slope (1),
//   stable (1 stable, 0 unstable), basin_lower (m), basin_upper (m), basin_measure (m),
//   n_fixed (fixed points in the cell)
// basin_* are NaN for unstable fixed points. basin_measure is the total length of scanned
// heights that return (at least basin_upper - basin_lower). Metadata: complete, cells_done,
// cells_total, and the model parameters of each variant.
Trace sweep_trace(const SweepSpec& spec, const SweepResult& result);

}  // namespace hoplab
