#pragma once
// Helpers shared by the analysis sources (private to src/slip).
#include <string>
#include <vector>

#include "hoplab/analysis/return_map.hpp"

namespace hoplab::analysis_detail {

// A fixed point or periodic solution is kept only if a step from it returns within this many
// metres (times max(1, |y|)) of its apex height; the map's integration noise is ~1e-11 m.
inline constexpr double kMaxApexResidual = 1e-8;

// P(y) without input checks: failures (including an apex below touchdown or an energy too low
// for the height) come back as !ok.
ApexMapResult try_apex_map(const StepModel& model, StepData& data, double y, double E,
                           const StepCommand& command, const Terrain& terrain);

// Throws InputError for a non-finite or out-of-range alpha, or a bad k.
void check_command(const StepCommand& command);
// Throws InputError unless E is finite, lo < hi are finite and n >= 2.
void check_scan(double E, const char* lo_name, double lo, const char* hi_name, double hi, int n);

}  // namespace hoplab::analysis_detail
