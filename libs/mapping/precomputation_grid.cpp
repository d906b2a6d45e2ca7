#include "mapping/precomputation_grid.h"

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

PrecomputationGrid::PrecomputationGrid(const ProbabilityGrid& grid, int width)
    : offset_(width - 1),
      stride_(grid.width() + width - 1),
      rows_(grid.height() + width - 1),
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
  // Rows first (w -> stride_ columns), then columns (h -> rows_ rows).
  std::vector<uint8_t> horizontal(static_cast<size_t>(h) * stride_);
  for (int y = 0; y < h; ++y) {
    slidingMaximum(&base[static_cast<size_t>(y) * w], w, 1, width, &horizontal[static_cast<size_t>(y) * stride_], 1,
                   &queue);
  }
  cells_.assign(static_cast<size_t>(rows_) * stride_, 0);
  for (int x = 0; x < stride_; ++x) {
    slidingMaximum(&horizontal[x], h, stride_, width, &cells_[x], stride_, &queue);
  }
}

int64_t PrecomputationGrid::sum(const std::vector<Eigen::Array2i>& cells, const Eigen::Array2i& lo,
                                const Eigen::Array2i& hi, int x_offset, int y_offset) const {
  int64_t total = 0;
  const bool inside = lo.x() + x_offset + offset_ >= 0 && lo.y() + y_offset + offset_ >= 0 &&
                      hi.x() + x_offset + offset_ < stride_ && hi.y() + y_offset + offset_ < rows_;
  if (!inside) {
    for (const auto& cell : cells) total += value(cell.x() + x_offset, cell.y() + y_offset);
    return total;
  }
  // Branch and bound spends its time here: no bounds checks when the whole scan is inside.
  const uint8_t* base = cells_.data() + static_cast<ptrdiff_t>(y_offset + offset_) * stride_ + x_offset + offset_;
  for (const auto& cell : cells) total += base[static_cast<ptrdiff_t>(cell.y()) * stride_ + cell.x()];
  return total;
}

PrecomputationGridStack::PrecomputationGridStack(const ProbabilityGrid& grid, int depth) {
  grids_.reserve(depth);
  for (int level = 0; level < depth; ++level) grids_.emplace_back(grid, 1 << level);
}

}  // namespace cairn::mapping
