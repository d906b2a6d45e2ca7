// Capturing and restoring the graph SLAM state (map_state.h), kept apart from the algorithms:
// GraphSlam, PoseGraph, LocalSlam and ConstraintBuilder members that only copy state in and out.

#include "core/options_check.h"
#include "mapping/map_state.h"

namespace cairn::mapping {
namespace {

// Unfinished submaps keep changing while mapping goes on: the state gets its own copy.
std::shared_ptr<const Submap> stableCopy(const std::shared_ptr<const Submap>& submap) {
  return submap->finished() ? submap : std::make_shared<const Submap>(*submap);
}

}  // namespace

std::vector<SubmapSamplerCounts> ConstraintBuilder::samplerCounts() const {
  std::vector<SubmapSamplerCounts> counts;
  for (const auto& [id, per_submap] : per_submap_) {
    counts.push_back({id, per_submap.sampler.numPulses(), per_submap.sampler.numSamples()});
  }
  return counts;
}

void ConstraintBuilder::restoreCounters(const std::vector<SubmapSamplerCounts>& counts, int num_searches) {
  per_submap_.clear();
  for (const SubmapSamplerCounts& c : counts) {
    per_submap_.try_emplace(c.submap, PerSubmap{FixedRatioSampler(options_.sampling_ratio, c.num_pulses, c.num_samples),
                                                nullptr});
  }
  num_searches_ = num_searches;
}

LocalSlam::LocalSlam(const LocalSlamOptions& options, const MotionFilterState& motion_filter,
                     ActiveSubmaps active_submaps, std::optional<NodeScan> last_node)
    : LocalSlam(options) {
  last_node_ = std::move(last_node);
  motion_filter_ = MotionFilter(options.motion_filter, motion_filter);
  active_submaps_ = std::move(active_submaps);
}

PoseGraph::PoseGraph(const PoseGraphOptions& options, const PoseGraphState& state,
                     const std::vector<std::shared_ptr<Submap>>& active_submaps)
    : PoseGraph(options) {
  std::lock_guard<std::mutex> lock(queue_mutex_);  // the worker reads its state only after taking this lock
  for (const NodeData& n : state.nodes) {
    nodes_.push_back({n.utime, n.T_local_node, n.T_global_node, n.points_node, n.submaps, n.T_previous_node});
  }
  for (const SubmapData& s : state.submaps) submaps_.push_back({s.submap, s.T_global_submap, s.submap->finished()});
  for (const auto& submap : active_submaps) submaps_[static_cast<size_t>(submap->id())].submap = submap;
  for (const ConstraintData& c : state.constraints) {
    constraints_.push_back({c.submap, c.node, c.T_submap_node, c.loop_closure});
  }
  constraint_builder_.restoreCounters(state.samplers, state.num_loop_closure_searches);
  T_global_local_ = state.T_global_local;
  nodes_since_optimization_ = state.nodes_since_optimization;
  num_optimizations_ = state.num_optimizations;
  num_loop_closures_dropped_ = state.num_loop_closures_dropped;
  last_optimization_s_ = state.last_optimization_s;
  publish();
}

PoseGraphState PoseGraph::captureState() {
  std::unique_lock<std::mutex> lock(queue_mutex_);
  // Held to the end: the worker takes no new work while the state is copied.
  queue_changed_.wait(lock, [this] { return queue_.empty() && !busy_; });
  PoseGraphState state;
  for (const NodeState& n : nodes_) {
    state.nodes.push_back({n.utime, n.T_local_node, n.T_global_node, n.points, n.submaps, n.T_previous_node});
  }
  for (const SubmapState& s : submaps_) state.submaps.push_back({stableCopy(s.submap), s.T_global_submap});
  for (const Constraint& c : constraints_) state.constraints.push_back({c.submap, c.node, c.T_submap_node, c.loop_closure});
  state.samplers = constraint_builder_.samplerCounts();
  state.T_global_local = T_global_local_;
  state.nodes_since_optimization = nodes_since_optimization_;
  state.num_optimizations = num_optimizations_;
  state.num_loop_closure_searches = constraint_builder_.numSearches();
  state.num_loop_closures_dropped = num_loop_closures_dropped_;
  state.last_optimization_s = last_optimization_s_;
  return state;
}

namespace {

// Local SLAM's own copies of the active submaps (oldest first): it keeps filling them.
ActiveSubmaps restoreActiveSubmaps(const MapState& state) {
  std::vector<std::shared_ptr<Submap>> active;
  for (int id : state.local_slam.active_submaps) {
    active.push_back(std::make_shared<Submap>(*state.pose_graph.submaps[static_cast<size_t>(id)].submap));
  }
  return ActiveSubmaps(state.options.local_slam.submaps, std::move(active),
                       static_cast<int>(state.pose_graph.submaps.size()));
}

}  // namespace

GraphSlam::GraphSlam(const MapState& state, const GraphSlamOptions& options)
    : options_(options::checked(options, "graph SLAM options")),
      local_slam_(options.local_slam, state.local_slam.motion_filter, restoreActiveSubmaps(state), state.local_slam.last_node),
      pose_graph_(options.pose_graph, state.pose_graph, local_slam_.activeSubmaps().submaps()),
      odometry_(state.odometry.begin(), state.odometry.end()),
      num_dropped_scans_(state.num_dropped_scans),
      num_scans_without_odometry_(state.num_scans_without_odometry),
      last_odometry_at_scan_(state.last_odometry_at_scan) {
  for (const NodeData& node : state.pose_graph.nodes) nodes_.push_back({node.utime, node.T_local_node});
  for (const ScanData& scan : state.scans) scans_.push_back({scan.utime, scan.T_local_base, scan.nearest_node});
  for (const SubmapData& s : state.pose_graph.submaps) submaps_.push_back(s.submap);
  for (const auto& submap : local_slam_.activeSubmaps().submaps()) submaps_[static_cast<size_t>(submap->id())] = submap;
}

MapState GraphSlam::captureState() {
  MapState state;
  state.options = options_;
  state.pose_graph = pose_graph_.captureState();
  state.local_slam.motion_filter = local_slam_.motionFilterState();
  state.local_slam.last_node = local_slam_.lastNode();
  for (const auto& submap : local_slam_.activeSubmaps().submaps()) state.local_slam.active_submaps.push_back(submap->id());
  state.odometry.assign(odometry_.begin(), odometry_.end());
  for (const ScanRecord& scan : scans_) state.scans.push_back({scan.utime, scan.T_local_base, scan.nearest_node});
  state.num_dropped_scans = num_dropped_scans_;
  state.num_scans_without_odometry = num_scans_without_odometry_;
  state.last_odometry_at_scan = last_odometry_at_scan_;
  return state;
}

}  // namespace cairn::mapping
