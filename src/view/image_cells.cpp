#include "image_cells.hpp"

#include <algorithm>
#include <set>
#include <utility>

namespace hoplab::view_detail {
namespace {

// The distinct values, ascending, and the bounds of each one's cell.
struct Axis {
  std::vector<double> values, lo, hi;
  std::size_t index(double v) const {
    return static_cast<std::size_t>(std::lower_bound(values.begin(), values.end(), v) -
                                    values.begin());
  }
};

Axis axis_of(const std::vector<double>& column, const std::vector<std::size_t>& rows) {
  std::set<double> distinct;
  for (std::size_t r : rows) distinct.insert(column[r]);
  Axis a;
  a.values.assign(distinct.begin(), distinct.end());
  const std::size_t n = a.values.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double before = i > 0 ? a.values[i] - a.values[i - 1] : 0;
    const double after = i + 1 < n ? a.values[i + 1] - a.values[i] : 0;
    const double below = i > 0 ? before : (n > 1 ? after : 1.0);
    const double above = i + 1 < n ? after : (n > 1 ? before : 1.0);
    a.lo.push_back(a.values[i] - 0.5 * below);
    a.hi.push_back(a.values[i] + 0.5 * above);
  }
  return a;
}

}  // namespace

std::vector<ImageCell> image_cells(const std::vector<double>& x, const std::vector<double>& y,
                                   const std::vector<std::size_t>& rows) {
  const Axis ax = axis_of(x, rows), ay = axis_of(y, rows);
  std::vector<ImageCell> cells;
  cells.reserve(rows.size());
  for (std::size_t r : rows) {
    ImageCell c;
    c.row = r;
    c.ix = ax.index(x[r]);
    c.iy = ay.index(y[r]);
    c.x = x[r];
    c.y = y[r];
    c.x_lo = ax.lo[c.ix];
    c.x_hi = ax.hi[c.ix];
    c.y_lo = ay.lo[c.iy];
    c.y_hi = ay.hi[c.iy];
    cells.push_back(c);
  }
  return cells;
}

std::vector<std::array<double, 4>> outline_segments(const std::vector<ImageCell>& cells,
                                                    const std::vector<char>& inside) {
  std::set<std::pair<std::size_t, std::size_t>> set;
  for (std::size_t i = 0; i < cells.size(); ++i)
    if (inside[i]) set.insert({cells[i].ix, cells[i].iy});
  auto in = [&](std::size_t ix, std::size_t iy) { return set.count({ix, iy}) > 0; };
  std::vector<std::array<double, 4>> segments;
  std::set<std::pair<std::size_t, std::size_t>> drawn;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const ImageCell& c = cells[i];
    if (!inside[i] || !drawn.insert({c.ix, c.iy}).second) continue;
    if (c.ix == 0 || !in(c.ix - 1, c.iy)) segments.push_back({c.x_lo, c.y_lo, c.x_lo, c.y_hi});
    if (!in(c.ix + 1, c.iy)) segments.push_back({c.x_hi, c.y_lo, c.x_hi, c.y_hi});
    if (c.iy == 0 || !in(c.ix, c.iy - 1)) segments.push_back({c.x_lo, c.y_lo, c.x_hi, c.y_lo});
    if (!in(c.ix, c.iy + 1)) segments.push_back({c.x_lo, c.y_hi, c.x_hi, c.y_hi});
  }
  return segments;
}

}  // namespace hoplab::view_detail
