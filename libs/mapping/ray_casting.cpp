#include "mapping/ray_casting.h"

#include <cmath>

namespace cairn::mapping {
namespace {

void growToFit(const RangeData& data, ProbabilityGrid* grid) {
  Eigen::Vector2f min = data.origin;
  Eigen::Vector2f max = data.origin;
  for (const PointCloud* points : {&data.returns, &data.misses}) {
    for (const auto& p : *points) {
      min = min.cwiseMin(p);
      max = max.cwiseMax(p);
    }
  }
  const Eigen::Vector2f margin = Eigen::Vector2f::Constant(static_cast<float>(grid->resolution()));
  grid->growToInclude(min - margin, max + margin);
}

}  // namespace

void insertRangeData(const RangeData& data_grid, bool insert_free_space, ProbabilityGrid* grid) {
  growToFit(data_grid, grid);
  grid->startUpdate();
  for (const auto& hit : data_grid.returns) grid->applyHit(grid->flatIndex(grid->cellIndex(hit)));
  if (!insert_free_space) return;
  const Eigen::Array2i origin = grid->cellIndex(data_grid.origin);
  const int width = grid->width();
  auto miss = [grid](int index) { grid->applyMiss(index); };
  for (const auto& hit : data_grid.returns) traceCells(origin, grid->cellIndex(hit), width, miss);
  for (const auto& end : data_grid.misses) {
    const Eigen::Array2i end_cell = grid->cellIndex(end);
    traceCells(origin, end_cell, width, miss);
    grid->applyMiss(grid->flatIndex(end_cell));
  }
}

}  // namespace cairn::mapping
