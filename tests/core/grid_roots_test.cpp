// grid_roots: brackets refined relative to x, and sign changes across jumps dropped on request.
#include "hoplab/core/grid_roots.hpp"

#include <gtest/gtest.h>

namespace hoplab {
namespace {

TEST(GridRoots, RelativeToleranceRefinesFarFromZero) {
  // A root at 3e18 on a grid 1e18 apart: an absolute width of 1e6 is below one ulp there, a
  // relative one converges; both must land on the root to ~1e-12 relative.
  auto f = [](double x) { return x - 3.3e18; };
  std::vector<double> grid = {1e18, 2e18, 3e18, 4e18};
  for (RootTolerance tolerance : {RootTolerance{1e6}, RootTolerance{0, 1e-12}}) {
    auto roots = grid_roots(f, grid, tolerance);
    ASSERT_EQ(roots.size(), 1u);
    EXPECT_NEAR(roots[0], 3.3e18, 1e-12 * 3.3e18);
  }
}

TEST(GridRoots, JumpsAreDroppedWhenAResidualIsGiven) {
  // A sign change across a discontinuity at x = 0.5 (no root), and a genuine root at 2.
  auto f = [](double x) { return x < 0.5 ? -1.0 : (x < 1.5 ? 1.0 : 2.0 - x); };
  std::vector<double> grid = {0, 1, 1.7, 3};
  EXPECT_EQ(grid_roots(f, grid, RootTolerance{1e-12}).size(), 2u);  // the jump counts as a root
  RootTolerance checked{1e-12};
  checked.max_residual = 1e-9;
  auto roots = grid_roots(f, grid, checked);
  ASSERT_EQ(roots.size(), 1u);
  EXPECT_NEAR(roots[0], 2.0, 1e-12);
}

}  // namespace
}  // namespace hoplab
