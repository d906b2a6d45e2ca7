#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/options.h"
#include "mapping/range_data.h"

namespace cairn::mapping {

// Cartographer's 2D defaults: hit 0.55, miss 0.49, probabilities clamped to [0.1, 0.9].
struct ProbabilityGridOptions {
  double resolution_m = 0.05;
  double hit_probability = 0.55;
  double miss_probability = 0.49;
  double min_probability = 0.1;
  double max_probability = 0.9;
  template <class V> void visit(V& v) {
    v("resolution_m", resolution_m, options::Range(0.001, 10.0));
    v("hit_probability", hit_probability, options::Range(0.5, 0.999));
    v("miss_probability", miss_probability, options::Range(0.001, 0.5));
    v("min_probability", min_probability, options::Range(0.001, 0.5));
    v("max_probability", max_probability, options::Range(0.5, 0.999));
  }
};

// A growing occupancy grid of probabilities in one flat row-major array. Cell (x, y) covers
// [origin + (x, y) * resolution, origin + (x + 1, y + 1) * resolution). A stored 0 means
// unknown. Each cell changes at most once between two startUpdate() calls, so a ray and a
// hit of the same scan never count twice in a cell.
class ProbabilityGrid {
 public:
  ProbabilityGrid(const ProbabilityGridOptions& options, const Eigen::Vector2f& center, int initial_cells = 100);
  // A grid read back from a saved state: `cells` (width x height, 0 = unknown) as cells()
  // gave them. `updatable`: false for a finished (cropped) grid, which keeps no update marks.
  ProbabilityGrid(const ProbabilityGridOptions& options, const Eigen::Vector2d& origin, int width, int height,
                  std::vector<float> cells, bool updatable);

  double resolution() const { return options_.resolution_m; }
  const Eigen::Vector2d& origin() const { return origin_; }
  int width() const { return width_; }
  int height() const { return height_; }
  const ProbabilityGridOptions& options() const { return options_; }

  // Inline: scan matching and map rendering call this for every point and cell.
  Eigen::Array2i cellIndex(const Eigen::Vector2f& point) const {
    const double inverse = 1.0 / options_.resolution_m;
    return {static_cast<int>(std::floor((point.x() - origin_.x()) * inverse)),
            static_cast<int>(std::floor((point.y() - origin_.y()) * inverse))};
  }
  Eigen::Vector2f cellCenter(const Eigen::Array2i& cell) const;
  bool contains(const Eigen::Array2i& cell) const {
    return cell.x() >= 0 && cell.y() >= 0 && cell.x() < width_ && cell.y() < height_;
  }
  int flatIndex(const Eigen::Array2i& cell) const { return cell.y() * width_ + cell.x(); }

  bool isKnown(const Eigen::Array2i& cell) const { return contains(cell) && cells_[flatIndex(cell)] > 0.f; }
  // The probability of a cell; unknown and outside cells read as min_probability.
  float probability(const Eigen::Array2i& cell) const {
    if (!contains(cell)) return min_probability_;
    const float p = cells_[flatIndex(cell)];
    return p > 0.f ? p : min_probability_;
  }
  // Raw cells (0 = unknown), row-major, width() per row.
  const std::vector<float>& cells() const { return cells_; }

  // Grows until the box [min, max] lies inside; each side that must grow grows by at least
  // half the current size, so repeated growth stays cheap.
  void growToInclude(const Eigen::Vector2f& min, const Eigen::Vector2f& max);
  // Shrinks to the known cells (plus a margin) and drops the update marks: for a grid that
  // will not change again.
  void cropToKnown(int margin_cells = 1);

  void startUpdate() { ++update_stamp_; }
  // Multiplies the odds of a cell that must be inside; false if already updated.
  bool applyHit(int flat_index) { return applyOdds(flat_index, hit_odds_); }
  bool applyMiss(int flat_index) { return applyOdds(flat_index, miss_odds_); }

  // Bounding box of the known cells, as [min, max] cell indices; false when all unknown.
  bool knownBounds(Eigen::Array2i* min, Eigen::Array2i* max) const;

 private:
  bool applyOdds(int flat_index, float odds);
  // Keeps cells [begin, end) of the current index range (begin may be negative).
  void resize(const Eigen::Array2i& begin, const Eigen::Array2i& end, bool keep_update_marks);

  ProbabilityGridOptions options_;
  Eigen::Vector2d origin_;
  int width_;
  int height_;
  std::vector<float> cells_;
  std::vector<uint32_t> updated_at_;
  uint32_t update_stamp_ = 1;
  float hit_odds_;
  float miss_odds_;
  float min_probability_;
  float max_probability_;
};

// The mean probability under `points` placed at `T_grid_points`: how well one pose fits, as
// the correlative matchers score it but without a search or a distance discount.
double meanProbability(const ProbabilityGrid& grid, const PointCloud& points, const Pose2& T_grid_points);

}  // namespace cairn::mapping
