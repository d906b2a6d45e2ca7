#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace cairn::sim {

struct Segment {
  Eigen::Vector2d a;
  Eigen::Vector2d b;
  bool glass = false;  // light passes (the lidar sees through it); sound and the robot do not
};

// What a ray is: a lidar beam (passes glass) or a sonar's sound (reflects off it).
enum class Ray { kLight, kSound };

// The static geometry lidar beams and sonar pings hit. Implementations accelerate ray casting with a
// uniform grid, so a cast visits only the cells along the ray.
class World {
 public:
  virtual ~World() = default;
  // Distance from `origin` along the unit vector `direction` to the first surface, if
  // one lies within max_range_m.
  virtual std::optional<double> raycast(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                                        double max_range_m, Ray ray = Ray::kLight) const = 0;
  // True if a disc of radius_m at p touches no surface.
  virtual bool isFree(const Eigen::Vector2d& p, double radius_m) const = 0;
  // Axis-aligned bounds (min, max).
  virtual std::pair<Eigen::Vector2d, Eigen::Vector2d> bounds() const = 0;
};

// Walls as line segments, bucketed in a uniform grid of cell_size_m.
class SegmentWorld : public World {
 public:
  explicit SegmentWorld(std::vector<Segment> segments, double cell_size_m = 1.0);

  std::optional<double> raycast(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction, double max_range_m,
                                Ray ray = Ray::kLight) const override;
  bool isFree(const Eigen::Vector2d& p, double radius_m) const override;
  std::pair<Eigen::Vector2d, Eigen::Vector2d> bounds() const override { return extent_; }
  const std::vector<Segment>& segments() const { return segments_; }

 private:
  template <class Visit> void visitCellsNear(const Eigen::Vector2d& p, double radius, const Visit& visit) const;
  int cellIndex(int ix, int iy) const { return iy * nx_ + ix; }

  std::vector<Segment> segments_;
  double cell_;
  Eigen::Vector2d min_, max_;  // of the grid, one cell beyond the walls
  std::pair<Eigen::Vector2d, Eigen::Vector2d> extent_;
  int nx_ = 0, ny_ = 0;
  std::vector<std::vector<int>> cells_;  // segment indices per cell
};

// An occupancy grid (map_server layout: row 0 at the bottom, origin at cell (0,0)'s
// corner); cells at or above the occupied threshold are walls.
class GridWorld : public World {
 public:
  GridWorld(int width, int height, double resolution_m, Eigen::Vector2d origin, std::vector<bool> occupied);

  std::optional<double> raycast(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction, double max_range_m,
                                Ray ray = Ray::kLight) const override;
  bool isFree(const Eigen::Vector2d& p, double radius_m) const override;
  std::pair<Eigen::Vector2d, Eigen::Vector2d> bounds() const override;

 private:
  bool occupiedCell(int ix, int iy) const {
    return ix >= 0 && iy >= 0 && ix < width_ && iy < height_ && occupied_[static_cast<size_t>(iy * width_ + ix)];
  }
  int width_, height_;
  double resolution_;
  Eigen::Vector2d origin_;
  std::vector<bool> occupied_;
};

// Segment file: one "x1 y1 x2 y2" per line (metres), "x1 y1 x2 y2 glass" for a pane the
// lidar sees through; '#' starts a comment.
// Throws std::runtime_error naming the file and line of a bad line.
std::vector<Segment> loadSegmentFile(const std::string& path);
// A PGM (P5 or P2) with its map_server YAML (image, resolution, origin,
// occupied_thresh, negate). Throws std::runtime_error with file and reason.
std::unique_ptr<GridWorld> loadOccupancyMap(const std::string& yaml_path);

}  // namespace cairn::sim
