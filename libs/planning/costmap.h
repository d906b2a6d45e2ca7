#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/options.h"
#include "planning/occupancy_grid.h"

namespace cairn::planning {

struct CostmapOptions {
  double robot_radius_m = 0.2;
  double inflation_radius_m = 0.6;
  double cost_scaling_per_m = 5.0;  // how fast the cost band decays beyond the robot radius
  int occupied_threshold = 65;      // grid cells at or above this percent are lethal
  std::string unknown_policy = "lethal";  // "lethal" or "free"
  double scan_obstacle_range_m = 4.0;     // scan points farther than this are not marked
  template <class V> void visit(V& v) {
    v("robot_radius_m", robot_radius_m, options::Range(0.01, 5.0));
    v("inflation_radius_m", inflation_radius_m, options::Range(0.01, 10.0));
    v("cost_scaling_per_m", cost_scaling_per_m, options::Range(0.0, 100.0));
    v("occupied_threshold", occupied_threshold, options::Range(1, 100));
    v("unknown_policy", unknown_policy, options::OneOf{"lethal", "free"});
    v("scan_obstacle_range_m", scan_obstacle_range_m, options::Range(0.0, 100.0));
  }
  bool isValid(std::string* error) const {
    if (inflation_radius_m >= robot_radius_m) return true;
    *error = "inflation_radius_m must be at least robot_radius_m";
    return false;
  }
};

// Traversal cost per cell, as in Nav2: 0 free, 1..252 the decaying band around
// obstacles, 253 the robot would touch an obstacle, 254 lethal.
class Costmap {
 public:
  static constexpr uint8_t kFree = 0;
  static constexpr uint8_t kMaxBand = 252;
  static constexpr uint8_t kInscribed = 253;
  static constexpr uint8_t kLethal = 254;

  Costmap() = default;
  // The static layer: lethal grid cells (and unknown ones if the policy says so), inflated.
  Costmap(const OccupancyGrid& grid, const CostmapOptions& options);

  // Marks points (map frame) lethal and inflates around them, e.g. a live scan.
  void addObstacles(const std::vector<Eigen::Vector2d>& points_map);

  bool empty() const { return width_ == 0 || height_ == 0; }
  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  Eigen::Vector2d origin() const { return origin_; }
  Eigen::Vector2d maxCorner() const { return origin_ + resolution_ * Eigen::Vector2d(width_, height_); }

  bool inside(const Eigen::Vector2d& p_map) const;
  // False when p is outside the map (or not finite).
  bool toCell(const Eigen::Vector2d& p_map, int* ix, int* iy) const;
  Eigen::Vector2d cellCenter(int ix, int iy) const;
  uint8_t cost(int ix, int iy) const { return costs_[index(ix, iy)]; }
  // Row-major costs, width() per row (for searches that walk cell indices).
  const uint8_t* costs() const { return costs_.data(); }
  // Lethal outside the map.
  uint8_t costAt(const Eigen::Vector2d& p_map) const;
  // The highest cost on the straight segment a-b (sampled at half a cell).
  uint8_t maxCostOnSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;

 private:
  struct KernelCell {
    int dx, dy;
    uint8_t cost;
  };
  size_t index(int ix, int iy) const { return static_cast<size_t>(iy) * static_cast<size_t>(width_) + static_cast<size_t>(ix); }
  void buildKernel(const CostmapOptions& options);
  void inflateFrom(int ix, int iy);
  bool isBoundaryLethal(int ix, int iy) const;

  int width_ = 0, height_ = 0;
  double resolution_ = 0.05;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  std::vector<uint8_t> costs_;
  std::vector<KernelCell> kernel_;
};

}  // namespace cairn::planning
