#include "hoplab/plan/commands.hpp"

#include <string>

#include "hoplab/core/errors.hpp"

namespace hoplab {

CommandSequence::CommandSequence(std::vector<CommandEntry> entries) : entries_(std::move(entries)) {
  if (entries_.empty())
    throw InputError("commands", "a non-empty list of {hop=, y=, vx= | dE=}", "{}");
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const CommandEntry& e = entries_[i];
    const std::string at = "commands[" + std::to_string(i + 1) + "]";
    int previous = i == 0 ? 0 : entries_[i - 1].hop;
    if (e.hop <= previous)
      throw InputError(at + ".hop", "> " + std::to_string(previous) + " (ascending)",
                       std::to_string(e.hop));
    if (i == 0 && e.hop != 1)
      throw InputError(at + ".hop", "1 (the first command sets hop 1's target)",
                       std::to_string(e.hop));
    if (i == 0 && !e.y)
      throw InputError(at + ".y", "given in the first command (the target height)", "nil");
    if (e.vx && e.dE)
      throw InputError(at, "a target vx or an energy change dE, not both", "vx and dE");
    if (!e.y && !e.vx && !e.dE) throw InputError(at, "a y, vx or dE", "none of them");
    if (e.y) require_positive((at + ".y").c_str(), *e.y);
    if (e.vx) require_nonnegative((at + ".vx").c_str(), *e.vx);
    if (e.dE) require_finite((at + ".dE").c_str(), *e.dE);
  }
}

HopTarget CommandSequence::target(int hop, double E_start, double m, double g) const {
  HopTarget target;
  const CommandEntry* current = nullptr;
  for (const CommandEntry& e : entries_) {
    if (e.hop > hop) break;
    if (e.y) target.y = *e.y;
    if (e.hop == hop) current = &e;
  }
  if (current && current->dE) target.dE = *current->dE;
  if (current && current->vx)
    target.dE = m * g * target.y + 0.5 * m * *current->vx * *current->vx - E_start;
  return target;
}

}  // namespace hoplab
