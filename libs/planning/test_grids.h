#pragma once

// Small hand-made grids shared by the planning tests.

#include "planning/occupancy_grid.h"

namespace cairn::planning::test {

// A free w x h grid (0.1 m cells, origin at 0, 0) with a one-cell border wall.
inline OccupancyGrid boxGrid(int w = 60, int h = 40) {
  OccupancyGrid grid;
  grid.width = w;
  grid.height = h;
  grid.resolution_m = 0.1;
  grid.cells.assign(static_cast<size_t>(w * h), 0);
  for (int x = 0; x < w; ++x) grid.cells[static_cast<size_t>(x)] = grid.cells[static_cast<size_t>((h - 1) * w + x)] = 100;
  for (int y = 0; y < h; ++y) grid.cells[static_cast<size_t>(y * w)] = grid.cells[static_cast<size_t>(y * w + w - 1)] = 100;
  return grid;
}

// boxGrid with a vertical wall at column x from row y0 to y1 (inclusive).
inline OccupancyGrid withWall(OccupancyGrid grid, int x, int y0, int y1) {
  for (int y = y0; y <= y1; ++y) grid.cells[static_cast<size_t>(y * grid.width + x)] = 100;
  return grid;
}

}  // namespace cairn::planning::test
