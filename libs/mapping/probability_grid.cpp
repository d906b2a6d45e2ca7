#include "mapping/probability_grid.h"

#include <algorithm>
#include <cmath>

namespace cairn::mapping {
namespace {

float odds(double p) { return static_cast<float>(p / (1.0 - p)); }

}  // namespace

ProbabilityGrid::ProbabilityGrid(const ProbabilityGridOptions& options, const Eigen::Vector2f& center, int initial_cells)
    : options_(options),
      origin_(center.cast<double>() - Eigen::Vector2d::Constant(0.5 * initial_cells * options.resolution_m)),
      width_(initial_cells),
      height_(initial_cells),
      cells_(static_cast<size_t>(initial_cells) * initial_cells, 0.f),
      updated_at_(cells_.size(), 0),
      hit_odds_(odds(options.hit_probability)),
      miss_odds_(odds(options.miss_probability)),
      min_probability_(static_cast<float>(options.min_probability)),
      max_probability_(static_cast<float>(options.max_probability)) {}

ProbabilityGrid::ProbabilityGrid(const ProbabilityGridOptions& options, const Eigen::Vector2d& origin, int width,
                                 int height, std::vector<float> cells, bool updatable)
    : options_(options),
      origin_(origin),
      width_(width),
      height_(height),
      cells_(std::move(cells)),
      updated_at_(updatable ? cells_.size() : 0, 0),
      hit_odds_(odds(options.hit_probability)),
      miss_odds_(odds(options.miss_probability)),
      min_probability_(static_cast<float>(options.min_probability)),
      max_probability_(static_cast<float>(options.max_probability)) {}

Eigen::Vector2f ProbabilityGrid::cellCenter(const Eigen::Array2i& cell) const {
  return (origin_ + (cell.cast<double>() + 0.5).matrix() * options_.resolution_m).cast<float>();
}

void ProbabilityGrid::growToInclude(const Eigen::Vector2f& min, const Eigen::Vector2f& max) {
  const Eigen::Array2i lo = cellIndex(min);
  const Eigen::Array2i hi = cellIndex(max);
  if (contains(lo) && contains(hi)) return;
  const Eigen::Array2i size(width_, height_);
  const Eigen::Array2i grow_low = (-lo).max(0);
  const Eigen::Array2i grow_high = (hi - size + 1).max(0);
  const Eigen::Array2i step = size / 2;
  const Eigen::Array2i add_low = (grow_low > 0).select(grow_low.max(step), 0);
  const Eigen::Array2i add_high = (grow_high > 0).select(grow_high.max(step), 0);
  resize(-add_low, size + add_high, true);
}

void ProbabilityGrid::cropToKnown(int margin_cells) {
  Eigen::Array2i lo, hi;
  if (!knownBounds(&lo, &hi)) return;
  resize((lo - margin_cells).max(0), (hi + 1 + margin_cells).min(Eigen::Array2i(width_, height_)), false);
  updated_at_.clear();
  updated_at_.shrink_to_fit();
}

void ProbabilityGrid::resize(const Eigen::Array2i& begin, const Eigen::Array2i& end, bool keep_update_marks) {
  const int new_width = end.x() - begin.x();
  const int new_height = end.y() - begin.y();
  std::vector<float> cells(static_cast<size_t>(new_width) * new_height, 0.f);
  std::vector<uint32_t> updated(keep_update_marks ? cells.size() : 0, 0);
  // Copy the overlap of old rows [0, height) x [0, width) and new [begin, end).
  const int x0 = std::max(0, begin.x());
  const int x1 = std::min(width_, end.x());
  for (int y = std::max(0, begin.y()); y < std::min(height_, end.y()); ++y) {
    const size_t from = static_cast<size_t>(y) * width_ + x0;
    const size_t to = static_cast<size_t>(y - begin.y()) * new_width + (x0 - begin.x());
    std::copy_n(cells_.begin() + from, x1 - x0, cells.begin() + to);
    if (keep_update_marks) std::copy_n(updated_at_.begin() + from, x1 - x0, updated.begin() + to);
  }
  cells_.swap(cells);
  updated_at_.swap(updated);
  origin_ += begin.cast<double>().matrix() * options_.resolution_m;
  width_ = new_width;
  height_ = new_height;
}

bool ProbabilityGrid::applyOdds(int flat_index, float update_odds) {
  if (updated_at_[flat_index] == update_stamp_) return false;
  updated_at_[flat_index] = update_stamp_;
  float& p = cells_[flat_index];
  const float prior = p > 0.f ? p : 0.5f;
  const float o = prior / (1.f - prior) * update_odds;
  p = std::clamp(o / (1.f + o), min_probability_, max_probability_);
  return true;
}

bool ProbabilityGrid::knownBounds(Eigen::Array2i* min, Eigen::Array2i* max) const {
  Eigen::Array2i lo(width_, height_);
  Eigen::Array2i hi(-1, -1);
  for (int y = 0; y < height_; ++y) {
    const float* row = cells_.data() + static_cast<size_t>(y) * width_;
    for (int x = 0; x < width_; ++x) {
      if (row[x] <= 0.f) continue;
      lo = lo.min(Eigen::Array2i(x, y));
      hi = hi.max(Eigen::Array2i(x, y));
    }
  }
  if (hi.x() < 0) return false;
  *min = lo;
  *max = hi;
  return true;
}

double meanProbability(const ProbabilityGrid& grid, const PointCloud& points, const Pose2& T_grid_points) {
  if (points.empty()) return 0.0;
  double sum = 0.0;
  for (const Eigen::Vector2f& p : points) {
    const Eigen::Vector2d q = T_grid_points * p.cast<double>();
    sum += grid.probability(grid.cellIndex(q.cast<float>()));
  }
  return sum / static_cast<double>(points.size());
}

}  // namespace cairn::mapping
