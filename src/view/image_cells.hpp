#pragma once
// The cells of an image plot (PlotKind::image; private to src/view): rows at (x, y) on the grid
// of their distinct values, each drawn as a rectangle reaching halfway to its neighbours (half
// a spacing beyond the ends; a grid of one value gets a unit width), and the outline of a set
// of cells: the sides that part a cell of the set from one outside it or from the grid's edge.
#include <array>
#include <cstddef>
#include <vector>

namespace hoplab::view_detail {

struct ImageCell {
  std::size_t row = 0;         // the trace row
  std::size_t ix = 0, iy = 0;  // grid indices
  double x = 0, y = 0, x_lo = 0, x_hi = 0, y_lo = 0, y_hi = 0;
};

// The cells of the rows (x[i], y[i]) for i in `rows`, in that order.
std::vector<ImageCell> image_cells(const std::vector<double>& x, const std::vector<double>& y,
                                   const std::vector<std::size_t>& rows);

// Segments {x1, y1, x2, y2} around the cells with inside[i] set (one flag per cell of `cells`).
std::vector<std::array<double, 4>> outline_segments(const std::vector<ImageCell>& cells,
                                                    const std::vector<char>& inside);

}  // namespace hoplab::view_detail
