#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/pose2.h"
#include "core/time.h"
#include "mapping/occupancy_grid.h"
#include "mapping/range_data.h"

namespace cairn::mapping {

struct MapState;  // map_state.h

enum class ScanStatus {
  kInserted,          // matched and added to the map as a node
  kMotionFiltered,    // matched, too close to the last node to add
  kNoValidPoints,     // no beam in range: pose predicted only
  kOutOfOrder,        // stamp not after the previous scan: dropped
};
const char* toString(ScanStatus status);

struct ScanResult {
  ScanStatus status = ScanStatus::kNoValidPoints;
  Pose2 T_map_base;    // the best estimate now: local estimate with the latest global correction
  Pose2 T_local_base;  // local SLAM's estimate (smooth, never jumps)
  double match_score = 0.0;
};

struct TrajectoryPoint {
  Utime utime = 0;
  Pose2 T_map_base;
};

struct MapperStatus {
  int num_scans = 0;
  int num_dropped_scans = 0;
  int num_nodes = 0;
  int num_submaps = 0;
  int num_constraints = 0;
  int num_loop_closures = 0;
  int num_loop_closures_dropped = 0;  // accepted, then dropped by the optimised graph (not counted above)
  int num_optimizations = 0;
  double last_optimization_s = 0.0;
  int num_scans_without_odometry = 0;  // predicted without odometry at the scan's stamp
  // Local SLAM's extra guesses in this run (not saved with the state): scans placed from one,
  // and guesses that beat the prediction but could not be told from poses along the step.
  int num_extra_predictions_taken = 0;
  int num_extra_predictions_indistinct = 0;
  int num_scan_to_scan_rejected = 0;  // nodes whose scan-to-scan match was not trusted (this run)
  // Loop closure's precomputed grids (a bounded cache): stacks built, and MB held now.
  int num_loop_closure_grids_built = 0;
  double loop_closure_grids_mb = 0.0;
  // Taken out by the overlapping-submaps trimmer (counted in num_submaps and num_nodes).
  int num_submaps_trimmed = 0;
  int num_nodes_trimmed = 0;
  // A particle filter's own figures (SLAM_STATUS num_particles, effective_sample_size,
  // num_resamples); empty for graph SLAM.
  struct ParticleFilter {
    int num_particles = 0;
    int num_steps = 0;
    int num_resamples = 0;
    double effective_sample_size = 0.0;  // after the last step, before its resampling
  };
  std::optional<ParticleFilter> particle_filter;
};

// A SLAM back end fed with odometry and scans: graph SLAM (mapping/graph_slam.h) or the
// particle filter (particle_slam/rbpf_mapper.h), made by slam/mapper_factory.h.
// All calls come from one thread.
class Mapper {
 public:
  virtual ~Mapper() = default;

  virtual void addOdometry(Utime utime, const Pose2& T_odom_base) = 0;
  // `scan_base`: origin = sensor position in the base frame; returns and misses (points along
  // beams that hit nothing; only their direction counts) in the base frame.
  virtual ScanResult addScan(Utime utime, const RangeData& scan_base) = 0;
  // Ends mapping: waits for the back end and runs a final optimisation.
  virtual void finish() = 0;

  // The optimised pose of every node.
  virtual std::vector<TrajectoryPoint> trajectory() const = 0;
  // The optimised pose at the stamp of any scan given so far (inserted or not): its local
  // estimate corrected as the nearest node was. Empty before the first node.
  virtual std::optional<Pose2> poseAt(Utime utime) const = 0;
  virtual OccupancyGrid occupancyGrid() const = 0;
  virtual MapperStatus status() const = 0;

  // Persistence (map_state.h): whether this mapper has a whole state that mapping can continue
  // from (graph SLAM), and that state, taken once the back end has processed the queued nodes
  // (finish() first for the final optimisation). Without one, captureState() throws
  // std::logic_error.
  virtual bool savesState() const { return false; }
  virtual MapState captureState();
};

}  // namespace cairn::mapping
