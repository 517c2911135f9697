#pragma once
// One cell of a sweep (private to src/analysis; the study is analysis/sweep.cpp): its fixed
// points, and the basin of each stable one, computed whole by SweepWorker::compute, or in
// three stages that workers share (SweepWorker::compute_task, advance_sweep_cell):
//   0  the fixed points (one task);
//   1  the destination of each scanned height (one task per height);
//   2  each basin edge, bisected (one task per edge).
// Both ways run the same computation, so they give the same rows bit for bit.
#include <cstddef>
#include <memory>
#include <vector>

#include "hoplab/analysis/sweep.hpp"

namespace hoplab::sweep_cell {

// A cell's indices into the spec's lists (variant-major, E fastest).
struct CellIndex {
  std::size_t variant, alpha, k, E;
};
CellIndex cell_index(const SweepSpec& spec, std::size_t cell);

class SweepWorker final : public CellWorker {
 public:
  SweepWorker(std::shared_ptr<const SweepSpec> spec, const Terrain& terrain)
      : spec_(std::move(spec)), terrain_(terrain), models_(spec_->variants.size()) {}

  CellRows compute(std::size_t index) override;
  CellRows compute_task(const CellTask& task) override;

 private:
  StepModel& model(std::size_t variant);

  std::shared_ptr<const SweepSpec> spec_;
  const Terrain& terrain_;
  std::vector<std::unique_ptr<StepModel>> models_;  // a copy of each variant, made when needed
};

// What follows stage outputs[0..] of `cell` (Study::advance).
CellPlan advance_sweep_cell(const SweepSpec& spec, std::size_t cell,
                            const std::vector<std::vector<CellRows>>& outputs);

}  // namespace hoplab::sweep_cell
