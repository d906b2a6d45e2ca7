#pragma once

// The whole graph SLAM state (options, nodes, submaps, constraints, local SLAM's active
// submaps and motion filter, the odometry and scan records), saved as msgpack so that a
// later run can continue mapping from it or localize on its submaps.
//
// File layout: a msgpack array [magic "CAIRN_MAP_STATE", format version, body map]; the
// body's keys are listed in map_state.cpp, the checks in map_state_decode.cpp. Grids and
// point clouds are msgpack bin blobs of little-endian float32. Loading checks everything
// (magic, version, types, sizes, finite numbers, indices, stamp order) and throws
// MapStateError naming the file and the problem.

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/pose2.h"
#include "core/time.h"
#include "mapping/constraint_builder.h"
#include "mapping/graph_slam.h"
#include "mapping/motion_filter.h"
#include "mapping/occupancy_grid.h"
#include "mapping/submap.h"

namespace cairn::mapping {

constexpr char kMapStateMagic[] = "CAIRN_MAP_STATE";
// 2: num_scans_without_odometry. 3: num_loop_closures_dropped (and the option
// pose_graph.max_loop_closure_residual_m in options_yaml). 5: trimmed_submaps and
// trimmer_finished_submaps (pose_graph.overlapping_submaps_trimmer). Other versions are refused (the options are strict YAML, so
// a state from another build's options would not load cleanly anyway): map the log again.
constexpr int kMapStateVersion = 5;

class MapStateError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct NodeData {
  Utime utime = 0;
  Pose2 T_local_node;
  Pose2 T_global_node;
  PointCloud points_node;    // the loop-closure points, in the node frame
  std::vector<int> submaps;  // ids of the submaps the node went into
  std::optional<Pose2> T_previous_node;  // the scan-to-scan relative pose, when trusted
};

struct SubmapData {
  std::shared_ptr<const Submap> submap;  // its id is its index; a trimmed one's stub (trimmedStub)
  Pose2 T_global_submap;
};

struct ConstraintData {
  int submap = 0;
  int node = 0;
  Pose2 T_submap_node;
  bool loop_closure = false;
};

struct PoseGraphState {
  std::vector<NodeData> nodes;
  std::vector<SubmapData> submaps;
  std::vector<ConstraintData> constraints;
  std::vector<SubmapSamplerCounts> samplers;
  Pose2 T_global_local;
  int nodes_since_optimization = 0;
  int num_optimizations = 0;
  int num_loop_closure_searches = 0;
  int num_loop_closures_dropped = 0;
  double last_optimization_s = 0.0;
  // Submaps the overlapping-submaps trimmer took out, in the order trimmed (finished, not
  // active, no constraint on them); a node all of whose submaps are trimmed is trimmed too.
  std::vector<int> trimmed_submaps;
  int trimmer_finished_submaps = 0;  // finished submaps when the trimmer last ran
};

struct LocalSlamState {
  MotionFilterState motion_filter;
  std::vector<int> active_submaps;  // ids, oldest first: the last one or two submaps
  std::optional<NodeScan> last_node;  // the next node's scan-to-scan reference
};

struct ScanData {
  Utime utime = 0;
  Pose2 T_local_base;
  int nearest_node = -1;  // the last node at or before the scan
};

struct MapState {
  GraphSlamOptions options;
  LocalSlamState local_slam;
  PoseGraphState pose_graph;
  std::vector<std::pair<Utime, Pose2>> odometry;  // the recent odometry samples kept for prediction
  std::vector<ScanData> scans;
  int num_dropped_scans = 0;
  int num_scans_without_odometry = 0;
  std::optional<Pose2> last_odometry_at_scan;
};

// msgpack bytes and back. `name` (a file path) starts every error message.
std::string encodeMapState(const MapState& state);
MapState decodeMapState(const std::string& bytes, const std::string& name);

// Files; errors (cannot open/write, corrupt, truncated, wrong version) throw MapStateError.
// saveMapState writes atomically (core/atomic_file.h): a crash mid-save leaves the previous
// state file whole.
void saveMapState(const std::string& path, const MapState& state);
MapState loadMapState(const std::string& path);
// True when the file starts with the state's magic (any version): how map loaders tell a
// state file from a map_server YAML.
bool isMapStateFile(const std::string& path);

// The state's map as GraphSlam::occupancyGrid() renders it: every submap at its global pose.
OccupancyGrid renderMapState(const MapState& state);

// A node-to-submap constraint as the pose graph holds it, with what checking it against
// ground truth needs. A submap's frame is local SLAM's frame moved to the sensor position of
// its first node (yaw as in the local frame), so a constraint's truth is the true motion
// from a member node of the same submap, through that member's intra-submap constraint.
struct ConstraintRecord {
  int submap = 0;
  int node = 0;
  Utime node_utime = 0;
  bool loop_closure = false;  // false: local SLAM's (the node went into the submap)
  Pose2 T_submap_node;
  // Mean probability of the node's loop-closure points in the submap's grid at T_submap_node
  // (the branch-and-bound score is of the coarse pose before refinement, and is not kept).
  double score = 0.0;
  // The same relative pose from the optimised global poses: what the graph made of it.
  Pose2 T_submap_node_optimized;
};
// Every constraint of the state's pose graph, in graph order.
std::vector<ConstraintRecord> constraintRecords(const MapState& state);

}  // namespace cairn::mapping
