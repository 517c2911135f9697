#pragma once
// Periodic searches over lists of apexes as a study of the cell engine
// (engine/cell_engine.hpp): for every (y, vx[, k or alpha]) cell, the alphas (periodic_alpha)
// or the stiffnesses (periodic_k) that make that apex a fixed point of the step.
#include <vector>

#include "hoplab/analysis/return_map.hpp"
#include "hoplab/engine/cell_engine.hpp"

namespace hoplab {

struct PeriodicScanSpec {
  const StepModel* model = nullptr;
  bool solve_k = false;       // false: solve for alpha (at each k); true: for k (at each alpha)
  std::vector<double> y, vx;  // apex heights (m) and speeds (m/s): every pair is a cell
  // Solving alpha: the stiffnesses (N/m), each a cell; empty: the model's own (no k column).
  // Solving k: the angles of attack (rad), each a cell.
  std::vector<double> at;
  double lo = 0.0, hi = 0.0;  // the range searched: alpha (rad) or k (N/m)
  int n = 64;                 // values scanned before refinement
};

// One cell per (y, vx, at) (y slowest). Keys: y (m), vx (m/s), then k (N/m) or alpha (rad);
// values, one row per solution in ascending order (a cell without any: one row of NaN with
// n_solutions = 0): alpha (rad) or k (N/m), slope (1), stable (1 or 0), n_solutions. A cell whose
// apex the model cannot take (below touchdown) fails with the model's message. InputError for
// an empty list, a non-finite value, a bad range or n < 2. The model must outlive the study.
Study periodic_scan_study(const PeriodicScanSpec& spec, const Terrain& terrain);

}  // namespace hoplab
