#pragma once

#include <cstdint>
#include <vector>

#include "mapping/probability_grid.h"

namespace cairn::mapping {

// For branch and bound: cell (x, y) holds the maximum probability over the original cells
// [x, x + width) x [y, y + width), as 0..255 between min and max probability (unknown is 0).
// Indices from -padding (at least width - 1) are stored, so every candidate offset of a
// window has a bound; grids of one stack share padding and stride, hence flat offsets.
class PrecomputationGrid {
 public:
  PrecomputationGrid(const ProbabilityGrid& grid, int width, int padding = -1);

  // The bound at original cell index (x, y); 0 outside.
  int value(int x, int y) const {
    const int sx = x + offset_;
    const int sy = y + offset_;
    if (sx < 0 || sy < 0 || sx >= stride_ || sy >= rows_) return 0;
    return cells_[static_cast<size_t>(sy) * stride_ + sx];
  }
  // Sums values at cells + (x_offset, y_offset), given the cells' bounding box [lo, hi] and
  // the cells also as flat offsets (y * stride() + x). Stops early, with a result of at most
  // `give_up_at`, once the sum can no longer exceed give_up_at.
  int64_t sum(const std::vector<Eigen::Array2i>& cells, const std::vector<int32_t>& flat, const Eigen::Array2i& lo,
              const Eigen::Array2i& hi, int x_offset, int y_offset, int64_t give_up_at) const;
  int stride() const { return stride_; }
  size_t memoryBytes() const { return cells_.size(); }
  // The smallest sum over n points whose score exceeds `score` (for sum()'s give_up_at: a
  // sum at or below this minus one scores at most `score`).
  int64_t sumAbove(double score, size_t n) const;
  // Turns a sum of values over n points into a mean probability.
  double toScore(int64_t sum, size_t n) const {
    return min_probability_ + (max_probability_ - min_probability_) * static_cast<double>(sum) / (255.0 * n);
  }

 private:
  int offset_;
  int stride_;
  int rows_;
  double min_probability_;
  double max_probability_;
  std::vector<uint8_t> cells_;
};

// Grids of width 1, 2, 4, ..., 2^(depth - 1), with one padding and stride.
class PrecomputationGridStack {
 public:
  PrecomputationGridStack(const ProbabilityGrid& grid, int depth);
  const PrecomputationGrid& at(int level) const { return grids_[level]; }
  int depth() const { return static_cast<int>(grids_.size()); }
  int stride() const { return grids_.front().stride(); }
  size_t memoryBytes() const {
    size_t bytes = 0;
    for (const PrecomputationGrid& grid : grids_) bytes += grid.memoryBytes();
    return bytes;
  }

 private:
  std::vector<PrecomputationGrid> grids_;
};

}  // namespace cairn::mapping
