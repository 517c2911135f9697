#pragma once
// One cell of a sweep (private to src/analysis; the study is analysis/sweep.cpp): its fixed
// points, and the basin of each stable one, computed whole by SweepWorker::compute, or in
// three stages that workers share (SweepWorker::compute_task, advance_sweep_cell):
//   fixed_points  the fixed points (one task);
//   destinations  the destination of each scanned height (one task per height);
//   edges         each basin edge, bisected (one task per edge)
// (sweep_stages.hpp: their ids and typed messages).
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
      : spec_(std::move(spec)), terrain_(terrain), data_(spec_->variants.size()) {}

  CellRows compute(std::size_t index) override;
  StagePayload compute_task(const CellTask& task) override;

 private:
  // The worker's workspace of a variant's model, made when first needed.
  StepData& data(std::size_t variant);

  std::shared_ptr<const SweepSpec> spec_;
  const Terrain& terrain_;
  std::vector<std::unique_ptr<StepData>> data_;  // one per variant
};

// What follows the finished stages of `cell` (Study::advance).
CellPlan advance_sweep_cell(const SweepSpec& spec, std::size_t cell,
                            const std::vector<StageOutputs>& stages);

}  // namespace hoplab::sweep_cell
