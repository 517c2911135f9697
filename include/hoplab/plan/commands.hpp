#pragma once
// Command sequences indexed by hop (paper sec. III.C): a target apex height, and either a target
// apex speed or an energy change, e.g. {{hop=1, y=0.5, vx=2.5}, {hop=4, dE=11.5}}. The target
// height holds until a later entry changes it; an energy change applies to its own hop only and
// goes through the extra pre-compression at touchdown, the only way a model changes its energy.
#include <optional>
#include <vector>

namespace hoplab {

struct CommandEntry {
  int hop = 1;
  std::optional<double> y;   // target apex height (m, absolute) from this hop on
  std::optional<double> vx;  // target apex speed (m/s) at the end of this hop
  std::optional<double> dE;  // energy change of this hop (J)
};

// What hop i must achieve: the apex height at its end and the energy it adds.
struct HopTarget {
  double y = 0.0;
  double dE = 0.0;
};

class CommandSequence {
 public:
  // Hops ascending from 1, each entry with at least one field, the first giving y; vx and dE
  // not both in one entry. Throws InputError naming `function` and the entry.
  CommandSequence(std::vector<CommandEntry> entries);

  // The target of `hop` when its start apex has energy E_start (J): a target vx at this hop
  // becomes the energy change that reaches m g y + m vx^2 / 2.
  HopTarget target(int hop, double E_start, double m, double g) const;

 private:
  std::vector<CommandEntry> entries_;
};

}  // namespace hoplab
