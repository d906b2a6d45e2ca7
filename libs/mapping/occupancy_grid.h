#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "core/grid_map.h"
#include "core/pose2.h"
#include "mapping/submap.h"

namespace cairn::mapping {

// The mapper's map: the stack's one grid (map_server / nav_msgs/OccupancyGrid layout,
// origin the lower-left corner of cell (0, 0), values -1 unknown, 0..100 occupancy percent).
using OccupancyGrid = core::GridMap;

// Fuses submaps placed at T_map_submap: per map cell, the log-odds of every submap cell
// under it add up (each submap is independent evidence about that cell).
OccupancyGrid renderOccupancyGrid(const std::vector<std::shared_ptr<const Submap>>& submaps,
                                  const std::vector<Pose2>& T_map_submap, double resolution_m);

// renderOccupancyGrid, bit for bit, without re-adding unchanged submaps: keeps the per-cell
// log-odds sum of the leading run of finished submaps (in index order, so every cell's float
// additions happen in the same order as in a full render) and on each render adds only the
// submaps after it. The cache restarts when one of its submaps is replaced or moved (poses
// compared bit for bit) or the map's lower-left corner moves (cell centres shift); growth
// up and right re-lays the cache out into the new bounds. Thread-safe.
class IncrementalOccupancyRenderer {
 public:
  explicit IncrementalOccupancyRenderer(double resolution_m) : resolution_m_(resolution_m) {}
  OccupancyGrid render(const std::vector<std::shared_ptr<const Submap>>& submaps,
                       const std::vector<Pose2>& T_map_submap);
  // How many submaps the cache held after the last render (for tests).
  int numCachedSubmaps() const;

 private:
  const double resolution_m_;
  mutable std::mutex mutex_;
  std::vector<std::shared_ptr<const Submap>> cached_submaps_;
  std::vector<Pose2> cached_poses_;
  Eigen::Vector2d cached_min_ = Eigen::Vector2d::Zero();
  int cached_width_ = 0;
  int cached_height_ = 0;
  std::vector<float> cached_log_odds_;
  std::vector<uint8_t> cached_known_;
  // Known-cell boxes (submap frame, from ProbabilityGrid::knownBounds) of finished submaps,
  // which never change: knownBounds scans the whole grid.
  struct FinishedBounds {
    std::shared_ptr<const Submap> submap;
    bool known;
    Eigen::Array2i lo, hi;
  };
  std::vector<FinishedBounds> finished_bounds_;
};

}  // namespace cairn::mapping
