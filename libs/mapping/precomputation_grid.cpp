#include "mapping/precomputation_grid.h"

#include <algorithm>
#include <cmath>

namespace cairn::mapping {
namespace {

// out[k] = max(in[k - width + 1 .. k]) for k in [0, n + width - 1), over a monotonic queue.
void slidingMaximum(const uint8_t* in, int n, int in_stride, int width, uint8_t* out, int out_stride,
                    std::vector<int>* queue) {
  queue->resize(n);
  int head = 0;
  int tail = 0;
  for (int k = 0; k < n + width - 1; ++k) {
    if (k < n) {
      while (tail > head && in[(*queue)[tail - 1] * in_stride] <= in[k * in_stride]) --tail;
      (*queue)[tail++] = k;
    }
    if ((*queue)[head] <= k - width) ++head;
    out[k * out_stride] = tail > head ? in[(*queue)[head] * in_stride] : 0;
  }
}

}  // namespace

PrecomputationGrid::PrecomputationGrid(const ProbabilityGrid& grid, int width, int padding)
    : offset_(std::max(padding, width - 1)),
      stride_(grid.width() + offset_),
      rows_(grid.height() + offset_),
      min_probability_(grid.options().min_probability),
      max_probability_(grid.options().max_probability) {
  const int w = grid.width();
  const int h = grid.height();
  std::vector<uint8_t> base(static_cast<size_t>(w) * h);
  const double scale = 255.0 / (max_probability_ - min_probability_);
  for (size_t i = 0; i < base.size(); ++i) {
    const float p = grid.cells()[i];
    base[i] = p > 0.f ? static_cast<uint8_t>(std::lround(std::max(0.0, (p - min_probability_) * scale))) : 0;
  }
  std::vector<int> queue;
  // Rows first (w -> w + width - 1 columns), then columns (h -> h + width - 1 rows); index
  // -(width - 1) lands at offset_ - (width - 1), and the padding beyond stays 0.
  const int skip = offset_ - (width - 1);
  std::vector<uint8_t> horizontal(static_cast<size_t>(h) * stride_, 0);
  for (int y = 0; y < h; ++y) {
    slidingMaximum(&base[static_cast<size_t>(y) * w], w, 1, width, &horizontal[static_cast<size_t>(y) * stride_ + skip],
                   1, &queue);
  }
  cells_.assign(static_cast<size_t>(rows_) * stride_, 0);
  for (int x = 0; x < stride_; ++x) {
    slidingMaximum(&horizontal[x], h, stride_, width, &cells_[static_cast<size_t>(skip) * stride_ + x], stride_,
                   &queue);
  }
}

int64_t PrecomputationGrid::sumAbove(double score, size_t n) const {
  // toScore(sum, n) > score  <=>  sum > (score - min) / (max - min) * 255 * n.
  const double limit = (score - min_probability_) / (max_probability_ - min_probability_) * 255.0 * static_cast<double>(n);
  if (limit < 0.0) return 0;
  return static_cast<int64_t>(std::floor(limit)) + 1;
}

int64_t PrecomputationGrid::sum(const std::vector<Eigen::Array2i>& cells, const std::vector<int32_t>& flat,
                                const Eigen::Array2i& lo, const Eigen::Array2i& hi, int x_offset, int y_offset,
                                int64_t give_up_at) const {
  const bool inside = lo.x() + x_offset + offset_ >= 0 && lo.y() + y_offset + offset_ >= 0 &&
                      hi.x() + x_offset + offset_ < stride_ && hi.y() + y_offset + offset_ < rows_;
  if (!inside) {
    // Partly outside the grid (the window is wider than the submap): bounds-checked, and
    // stopping early the same way.
    const size_t n = cells.size();
    int64_t total = 0;
    for (size_t k = 0; k < n; ++k) {
      total += value(cells[k].x() + x_offset, cells[k].y() + y_offset);
      if ((k & 15) == 15 && total + 255 * static_cast<int64_t>(n - k - 1) <= give_up_at) return total;
    }
    return total;
  }
  // Branch and bound spends its time here. Every value is at most 255: once even all the
  // rest at 255 cannot lift the sum above give_up_at, the candidate is pruned anyway.
  const uint8_t* base = cells_.data() + static_cast<ptrdiff_t>(y_offset + offset_) * stride_ + x_offset + offset_;
  const size_t n = flat.size();
  constexpr size_t kBlock = 16;
  int64_t total = 0;
  size_t k = 0;
  for (; k + kBlock <= n; k += kBlock) {
    int block = 0;
    for (size_t j = k; j < k + kBlock; ++j) block += base[flat[j]];
    total += block;
    if (total + 255 * static_cast<int64_t>(n - k - kBlock) <= give_up_at) return total;
  }
  for (; k < n; ++k) total += base[flat[k]];
  return total;
}

PrecomputationGridStack::PrecomputationGridStack(const ProbabilityGrid& grid, int depth) {
  grids_.reserve(depth);
  for (int level = 0; level < depth; ++level) grids_.emplace_back(grid, 1 << level, (1 << (depth - 1)) - 1);
}

}  // namespace cairn::mapping
