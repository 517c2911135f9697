// Did-you-mean suggestions: distances against hand-counted edits.
#include "hoplab/core/suggestion.hpp"

#include <gtest/gtest.h>

namespace hoplab {
namespace {

TEST(Suggestion, EditDistanceCountsInsertionsDeletionsSubstitutionsAndSwaps) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);  // k->s, e->i, +g
  EXPECT_EQ(edit_distance("fixed_point", "fixed_points"), 1u);
  EXPECT_EQ(edit_distance("setp", "step"), 1u);  // one swap of neighbours
  EXPECT_EQ(edit_distance("step_width", "width"), 5u);
}

TEST(Suggestion, SuggestsOnlyCloseNames) {
  const std::vector<std::string> methods = {"step", "run", "fixed_points", "apex_map"};
  EXPECT_EQ(did_you_mean("fixed_point", methods), "; did you mean 'fixed_points'?");
  EXPECT_EQ(did_you_mean("setp", methods), "; did you mean 'step'?");
  EXPECT_EQ(did_you_mean("fixed", methods), "; did you mean 'fixed_points'?");  // a prefix
  EXPECT_EQ(did_you_mean("zzz", methods), "");
  EXPECT_EQ(did_you_mean("basin", methods), "");
  EXPECT_EQ(closest_name("step_width", {"width", "length", "max_height", "seed"}), "");
  EXPECT_EQ(closest_name("widht", {"width", "length", "max_height", "seed"}), "width");
}

}  // namespace
}  // namespace hoplab
