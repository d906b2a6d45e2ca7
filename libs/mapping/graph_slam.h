#pragma once

#include <deque>
#include <memory>

#include "mapping/local_slam.h"
#include "mapping/mapper_interface.h"
#include "mapping/pose_graph.h"

namespace cairn::mapping {

struct MapState;  // map_state.h

struct GraphSlamOptions {
  LocalSlamOptions local_slam;
  PoseGraphOptions pose_graph;
  template <class V> void visit(V& v) {
    v("local_slam", local_slam);
    v("pose_graph", pose_graph);
  }
};

// Cartographer-style graph SLAM: local SLAM on submaps in the calling thread, loop closure
// and sparse pose adjustment in the pose graph's background thread.
class GraphSlam : public Mapper {
 public:
  explicit GraphSlam(const GraphSlamOptions& options);

  void addOdometry(Utime utime, const Pose2& T_odom_base) override;
  ScanResult addScan(Utime utime, const RangeData& scan_base) override;
  void finish() override { pose_graph_.runFinalOptimization(); }

  std::vector<TrajectoryPoint> trajectory() const override;
  std::optional<Pose2> poseAt(Utime utime) const override;
  OccupancyGrid occupancyGrid() const override;
  MapperStatus status() const override;

  // Persistence (map_state.h): graph SLAM continuing from a saved state
  // (`options` normally state.options), and the whole state (Mapper::captureState).
  GraphSlam(const MapState& state, const GraphSlamOptions& options);
  bool savesState() const override { return true; }
  MapState captureState() override;

 private:
  struct NodeRecord {
    Utime utime;
    Pose2 T_local_node;
  };
  struct ScanRecord {
    Utime utime;
    Pose2 T_local_base;
    int nearest_node;  // the last node at or before this scan
  };

  Pose2 predict(Utime utime) const;
  Pose2 constantVelocity(Utime utime) const;  // from the last two scans' local poses
  std::vector<AlternativePrediction> alternativePredictions(Utime utime, const Pose2& predicted) const;
  // Whether moving to T_local_base at utime keeps the acceleration since the last two scans
  // within extra_predictions.max_acceleration_mps2.
  bool plausibleVelocityChange(Utime utime, const Pose2& T_local_base) const;
  std::optional<Pose2> odometryAt(Utime utime) const;
  Pose2 T_global_node(const PoseGraphSnapshot& snapshot, int node) const;
  // Swaps in the stubs of the submaps the snapshot says were trimmed, so that their grids
  // are freed (the renderer drops its copies at the next render).
  void releaseTrimmedSubmaps(const PoseGraphSnapshot& snapshot);

  GraphSlamOptions options_;
  LocalSlam local_slam_;
  PoseGraph pose_graph_;
  std::deque<std::pair<Utime, Pose2>> odometry_;
  std::vector<ScanRecord> scans_;
  std::vector<NodeRecord> nodes_;
  std::vector<std::shared_ptr<const Submap>> submaps_;
  size_t num_trimmed_released_ = 0;  // of the snapshot's trimmed_submaps
  int num_dropped_scans_ = 0;
  int num_scans_without_odometry_ = 0;
  int num_extra_predictions_taken_ = 0;
  int num_extra_predictions_indistinct_ = 0;
  int num_scan_to_scan_rejected_ = 0;
  std::optional<Pose2> last_odometry_at_scan_;
  // The MAP is rendered every few seconds while mapping; only the active submaps change
  // between optimisations.
  mutable IncrementalOccupancyRenderer renderer_{options_.local_slam.submaps.grid.resolution_m};
};

}  // namespace cairn::mapping
