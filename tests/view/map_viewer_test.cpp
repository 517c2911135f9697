// The map viewer (view/map_viewer.hpp): a sweep-like trace becomes a grid of cells holding their
// rows, coloured by the representative row's value; the page carries every row for hovering
// and the cells' runs for clicking.
#include "hoplab/view/map_viewer.hpp"

#include <gtest/gtest.h>

#include "hoplab/core/errors.hpp"
#include "view_support.hpp"

namespace hoplab {
namespace {

constexpr double kDeg = M_PI / 180;

// Three alphas (deg 10, 12, 15: uneven) by two k. Cell (12 deg, 2000) has two fixed points,
// the first without a slope; cell (15 deg, 4000) has none (a row of NaN); one row has no alpha.
Trace sweep_like() {
  Trace trace({"alpha", "k", "y", "vx", "slope", "stable"});
  for (double a : {15.0, 10.0, 12.0})
    for (double k : {4000.0, 2000.0}) {
      if (a == 15 && k == 4000) {
        trace.push({a * kDeg, k, NAN, NAN, NAN, NAN});
      } else if (a == 12 && k == 2000) {
        trace.push({a * kDeg, k, 0.45, 2.4, NAN, 0});
        trace.push({a * kDeg, k, 0.5, 2.5, 0.8, 1});
      } else {
        trace.push({a * kDeg, k, 0.5, 2.5, a / 10 + k / 1e4, 0});
      }
    }
  trace.push({NAN, 2000, 0.5, 2.5, 9, 0});
  return trace;
}

TEST(MapGrid, CellsHoldTheirRowsOnASortedGrid) {
  const Trace trace = sweep_like();
  const MapGrid grid = map_grid(trace, "alpha", "k", "slope");
  ASSERT_EQ(grid.x.size(), 3u);
  EXPECT_DOUBLE_EQ(grid.x[0], 10 * kDeg);
  EXPECT_DOUBLE_EQ(grid.x[2], 15 * kDeg);
  EXPECT_EQ(grid.y, (std::vector<double>{2000, 4000}));
  ASSERT_EQ(grid.cells.size(), 6u);
  const MapCell& two = grid.cells[grid.cell_index(1, 0)];  // 12 deg, 2000
  ASSERT_EQ(two.rows.size(), 2u);
  EXPECT_EQ(*two.representative, two.rows[1]) << "the first row with a finite value";
  const MapCell& none = grid.cells[grid.cell_index(2, 1)];  // 15 deg, 4000
  ASSERT_EQ(none.rows.size(), 1u);
  EXPECT_TRUE(std::isnan(trace.column("slope")[*none.representative]));
  std::size_t rows = 0;
  for (const MapCell& cell : grid.cells) rows += cell.rows.size();
  EXPECT_EQ(rows, trace.row_count() - 1) << "the row without alpha is on no cell";
}

TEST(MapViewer, ThePageHoldsValuesRowsAndRuns) {
  const Trace trace = sweep_like();
  MapInput input;
  input.trace = &trace;
  input.x = "alpha";
  input.y = "k";
  input.color = "slope";
  const MapGrid grid = map_grid(trace, input.x, input.y, input.color);
  input.runs.resize(grid.cells.size());
  input.runs[grid.cell_index(0, 0)] = test::slip_input();
  input.runs[grid.cell_index(2, 0)] = test::failed_input();
  const nlohmann::json data = test::viewer_data(map_viewer(input, grid, {}));
  ASSERT_EQ(data["kind"], "map");
  const nlohmann::json& map = data["map"];
  EXPECT_NEAR(map["x"][1].get<double>(), 12, 1e-9) << "alpha shown in deg";
  EXPECT_EQ(map["xlabel"], "alpha (deg)");
  EXPECT_EQ(map["colorlabel"], "slope");
  // Cell values: the representative row's slope, by hand.
  EXPECT_NEAR(map["value"][grid.cell_index(0, 0)].get<double>(), 1.0 + 0.2, 1e-9);
  EXPECT_NEAR(map["value"][grid.cell_index(1, 0)].get<double>(), 0.8, 1e-9);
  EXPECT_TRUE(map["value"][grid.cell_index(2, 1)].is_null());
  EXPECT_EQ(map["rows"][grid.cell_index(1, 0)].size(), 2u);
  EXPECT_EQ(map["rows"][grid.cell_index(1, 0)][0].size(), trace.column_count());
  EXPECT_EQ(map["run_index"][grid.cell_index(0, 0)], 0);
  EXPECT_EQ(map["run_index"][grid.cell_index(2, 0)], 1);
  EXPECT_EQ(map["run_index"][grid.cell_index(1, 1)], -1);
  ASSERT_EQ(data["runs"].size(), 2u);
  EXPECT_EQ(data["runs"][0]["body"], "point_mass");
  EXPECT_FALSE(data["runs"][1]["ok"].get<bool>());
}

TEST(MapViewer, BadInputIsNamed) {
  const Trace trace = sweep_like();
  MapInput input;
  input.trace = &trace;
  input.x = "alpha";
  input.y = "kk";
  input.color = "slope";
  const test::ScratchFolder scratch("map-bad");
  const std::filesystem::path& folder = scratch.path();
  const std::string path = (folder / "map.html").string();
  try {
    write_map_viewer(input, {}, path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "y must be a column of the trace (alpha, k, y, vx, slope, stable), got \"kk\"");
  }
  input.y = "k";
  EXPECT_THROW(write_map_viewer(input, {}, (folder / "map.svg").string()), InputError);
  const MapGrid grid = map_grid(trace, "alpha", "k", "slope");
  input.runs.resize(grid.cells.size());
  RunInput off_ground = test::leg_input();
  off_ground.terrain.clear();  // flat at 0: the second stance is 4 cm below it
  input.runs[grid.cell_index(0, 1)] = off_ground;
  try {
    write_map_viewer(input, {}, path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("the run of the cell alpha = " +
                                              format_number(10 * kDeg) + ", k = 4000: terrain must",
                                          0),
              0u)
        << e.what();
  }
  input.runs.clear();
  Trace empty({"alpha", "k", "slope"});
  input.trace = &empty;
  EXPECT_THROW(write_map_viewer(input, {}, path), InputError);
  EXPECT_TRUE(std::filesystem::is_empty(folder));
}

}  // namespace
}  // namespace hoplab
