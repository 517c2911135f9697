#pragma once
// Parameter sweeps of the apex return map (paper Fig. 3) as studies of the cell engine
// (engine/cell_engine.hpp): over lists of angles of attack alpha, stiffnesses k and energy
// levels E, and over one or more models (e.g. the two knee directions of a SLIPic leg), every
// cell's fixed points with slope and stability, and the basin of attraction of each stable
// one. A stability map (alpha, k grid, fixed points only) is the same sweep without basins.
#include <cstddef>
#include <string>
#include <vector>

#include "hoplab/analysis/return_map.hpp"
#include "hoplab/core/terrain.hpp"
#include "hoplab/core/trace.hpp"
#include "hoplab/engine/cell_engine.hpp"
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
  int max_iterations = 1000;      // basin: iterations for an apex to return
  bool basins = true;             // false: fixed points only (a stability map)
  double basin_tolerance = 1e-9;  // m: basin edges are bisected to this
};

// Most cells one sweep takes (models x alpha x k x E): days of work at a few milliseconds a
// cell. More is an InputError naming the count.
inline constexpr std::size_t kMaxSweepCells = 1'000'000;

// The sweep as a study: one cell per (variant, alpha, k, E), variant-major, then alpha, k, E
// (E fastest), each computed in the worker's own data of its model. Keys:
// [variant_column] alpha (rad), k (N/m), E (J); values (one row per fixed point, ascending y;
// a cell without any gives one row of NaN with n_fixed = 0):
//   y (m), vx (m/s), slope (1), stable (1 stable, 0 unstable),
//   basin_lower (m), basin_upper (m), basin_measure (m)   (with basins; NaN when unstable)
//   n_fixed (fixed points in the cell)
// basin_measure is the total length of scanned heights that return (at least basin_upper -
// basin_lower). The study is thread-safe when the terrain and every model are. InputError for
// an empty list, a value out of range, more than kMaxSweepCells cells or a bad height scan. The
// models and the terrain must outlive the study.
Study sweep_study(const SweepSpec& spec, const Terrain& terrain);

// study_trace of the sweep, with the model parameters of each variant in the metadata.
Trace sweep_trace(const SweepSpec& spec, const Study& study, const StudyResult& result);

struct StabilityMapSpec {
  double alpha_min = 0.0, alpha_max = 0.0;  // rad
  int n_alpha = 20;
  double k_min = 0.0, k_max = 0.0;  // N/m
  int n_k = 20;
  double E = 0.0;                   // J
  double y_min = 0.0, y_max = 0.0;  // m
  int n_heights = 200;
};

// alpha_min, alpha_max, n_alpha, k_min, k_max, n_k, E, y_min, y_max, n (= n_heights)
template <>
const ParameterTable<StabilityMapSpec>& parameter_table<StabilityMapSpec>();

// The evenly spaced (alpha, k) grid of a stability map at one energy level, as a sweep of
// `model` without basins. InputError for a bad range, alpha or k_min.
SweepSpec stability_map_sweep(const StepModel& model, const StabilityMapSpec& spec);

}  // namespace hoplab
