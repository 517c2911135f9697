#pragma once
// "did you mean 'fixed_points'?" for a misspelt name: the closest known name by edit distance.
#include <string>
#include <vector>

namespace hoplab {

// The number of single-character insertions, deletions, substitutions and swaps of two
// neighbours that turn `a` into `b` (optimal string alignment distance).
std::size_t edit_distance(const std::string& a, const std::string& b);

// The known name closest to `given`, if it is close enough to be a slip of the keyboard (at most
// one edit per three characters, at least one; or `given` a prefix of it), else "".
std::string closest_name(const std::string& given, const std::vector<std::string>& known);

// "; did you mean 'NAME'?" with closest_name, or "" when no name is close.
std::string did_you_mean(const std::string& given, const std::vector<std::string>& known);

}  // namespace hoplab
