#pragma once

#include "mapping/probability_grid.h"
#include "mapping/range_data.h"

namespace cairn::mapping {

// Inserts a scan given in the grid frame: every return cell gets a hit; with
// insert_free_space, every cell crossed by a ray from the origin (up to, not including, a
// return's cell; the whole ray for a miss) gets a miss. Grows the grid as needed. Rays are
// traced with integer Bresenham over cells.
void insertRangeData(const RangeData& data_grid, bool insert_free_space, ProbabilityGrid* grid);

// Calls visit(flat_index) for each cell on the segment from cell a to cell b, excluding b.
template <class F> void traceCells(const Eigen::Array2i& a, const Eigen::Array2i& b, int width, F&& visit) {
  int x = a.x();
  int y = a.y();
  const int dx = std::abs(b.x() - x);
  const int dy = -std::abs(b.y() - y);
  const int sx = x < b.x() ? 1 : -1;
  const int sy = y < b.y() ? 1 : -1;
  int error = dx + dy;
  while (x != b.x() || y != b.y()) {
    visit(y * width + x);
    const int e2 = 2 * error;
    if (e2 >= dy) {
      error += dy;
      x += sx;
    }
    if (e2 <= dx) {
      error += dx;
      y += sy;
    }
  }
}

}  // namespace cairn::mapping
