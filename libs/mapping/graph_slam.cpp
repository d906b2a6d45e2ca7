#include "mapping/graph_slam.h"

#include <algorithm>

#include "core/options_check.h"
#include "mapping/map_state.h"

namespace cairn::mapping {

GraphSlam::GraphSlam(const GraphSlamOptions& options)
    : options_(options::checked(options, "graph SLAM options")),
      local_slam_(options.local_slam),
      pose_graph_(options.pose_graph) {}

void GraphSlam::addOdometry(Utime utime, const Pose2& T_odom_base) {
  if (!odometry_.empty() && utime <= odometry_.back().first) return;
  odometry_.emplace_back(utime, T_odom_base);
  // Keep what interpolation at the next scans can still need.
  const Utime keep_from = scans_.empty() ? utime - secondsToUtime(10.0) : scans_.back().utime - secondsToUtime(1.0);
  while (odometry_.size() > 2 && odometry_[1].first < keep_from) odometry_.pop_front();
}

std::optional<Pose2> GraphSlam::odometryAt(Utime utime) const {
  if (odometry_.empty()) return std::nullopt;
  if (utime <= odometry_.front().first) return odometry_.front().second;
  if (utime >= odometry_.back().first) {
    // Past the newest sample: extrapolate its velocity for at most half a second; beyond
    // that the odometry is missing (a frozen extrapolation would predict no motion, and the
    // step to the next sample would count again the motion scan matching already found).
    if (odometry_.size() < 2 || utime == odometry_.back().first) return odometry_.back().second;
    const auto& [t1, T1] = odometry_.back();
    const auto& [t0, T0] = odometry_[odometry_.size() - 2];
    if (utime - t1 > secondsToUtime(0.5)) return std::nullopt;
    if (t1 - t0 < secondsToUtime(1e-3)) return T1;
    const double horizon = static_cast<double>(utime - t1);
    return T1 * Pose2::exp((horizon / static_cast<double>(t1 - t0)) * T0.between(T1).log());
  }
  const auto after = std::lower_bound(odometry_.begin(), odometry_.end(), utime,
                                      [](const auto& sample, Utime t) { return sample.first < t; });
  const auto before = after - 1;
  const double t = static_cast<double>(utime - before->first) / static_cast<double>(after->first - before->first);
  return Pose2::interpolate(before->second, after->second, t);
}

Pose2 GraphSlam::constantVelocity(Utime utime) const {
  const Pose2& last = scans_.back().T_local_base;
  if (scans_.size() < 2) return last;
  const ScanRecord& previous = scans_[scans_.size() - 2];
  const double dt_previous = static_cast<double>(scans_.back().utime - previous.utime);
  const double t = dt_previous > 0 ? static_cast<double>(utime - scans_.back().utime) / dt_previous : 0.0;
  return last * Pose2::exp(std::min(t, 2.0) * previous.T_local_base.between(last).log());
}

bool GraphSlam::plausibleVelocityChange(Utime utime, const Pose2& T_local_base) const {
  if (scans_.size() < 2) return true;
  const ScanRecord& last = scans_.back();
  const ScanRecord& previous = scans_[scans_.size() - 2];
  const double dt = utimeToSeconds(utime - last.utime);
  const double dt_previous = utimeToSeconds(last.utime - previous.utime);
  if (dt <= 0.0 || dt_previous <= 0.0) return true;
  // Both velocities in the frame of the last scan.
  const Pose2 step_previous = previous.T_local_base.between(last.T_local_base);
  const Eigen::Vector2d v_previous =
      Pose2(0.0, 0.0, -step_previous.yaw()) * (step_previous.translation() / dt_previous);
  const Eigen::Vector2d v = last.T_local_base.between(T_local_base).translation() / dt;
  return (v - v_previous).norm() <= options_.local_slam.extra_predictions.max_acceleration_mps2 * dt;
}

std::vector<AlternativePrediction> GraphSlam::alternativePredictions(Utime utime, const Pose2& predicted) const {
  std::vector<AlternativePrediction> alternatives;
  if (scans_.empty()) return alternatives;
  const auto& extra = options_.local_slam.extra_predictions;
  const Pose2& last = scans_.back().T_local_base;
  if (extra.constant_velocity.enabled) {
    alternatives.push_back({constantVelocity(utime), extra.constant_velocity.min_score_gain});
  }
  if (extra.no_motion.enabled) alternatives.push_back({last, extra.no_motion.min_score_gain});
  if (extra.reversed_odometry.enabled) {
    const Pose2 d = last.between(predicted);
    const Pose2 reversed = last * Pose2(-d.x(), -d.y(), d.yaw());
    if (plausibleVelocityChange(utime, reversed)) {
      alternatives.push_back({reversed, extra.reversed_odometry.min_score_gain});
    }
  }
  return alternatives;
}

Pose2 GraphSlam::predict(Utime utime) const {
  if (scans_.empty()) return Pose2();
  const auto odometry = odometryAt(utime);
  if (odometry && last_odometry_at_scan_) return scans_.back().T_local_base * last_odometry_at_scan_->between(*odometry);
  return constantVelocity(utime);  // no odometry at this scan or at the last one
}

ScanResult GraphSlam::addScan(Utime utime, const RangeData& scan_base) {
  ScanResult result;
  const auto snapshot = pose_graph_.snapshot();
  releaseTrimmedSubmaps(*snapshot);
  if (!scans_.empty() && utime <= scans_.back().utime) {
    ++num_dropped_scans_;
    result.status = ScanStatus::kOutOfOrder;
    result.T_local_base = scans_.back().T_local_base;
    result.T_map_base = snapshot->T_global_local * result.T_local_base;
    return result;
  }
  if (!odometryAt(utime)) ++num_scans_without_odometry_;
  const Pose2 predicted = predict(utime);
  LocalSlamResult local = local_slam_.addScan(utime, scan_base, predicted, alternativePredictions(utime, predicted));
  last_odometry_at_scan_ = odometryAt(utime);
  num_extra_predictions_taken_ += local.extra_prediction_taken ? 1 : 0;
  num_extra_predictions_indistinct_ += local.extra_predictions_indistinct;
  num_scan_to_scan_rejected_ += local.scan_to_scan_rejected ? 1 : 0;
  result.T_local_base = local.T_local_base;
  result.T_map_base = snapshot->T_global_local * local.T_local_base;
  result.match_score = local.match_score;
  result.status = !local.matched ? ScanStatus::kNoValidPoints
                                 : (local.insertion ? ScanStatus::kInserted : ScanStatus::kMotionFiltered);
  if (local.insertion) {
    for (const auto& submap : local.insertion->submaps) {
      if (submap->id() == static_cast<int>(submaps_.size())) submaps_.push_back(submap);
    }
    nodes_.push_back({utime, local.T_local_base});
    pose_graph_.addNode(std::move(*local.insertion));
  }
  scans_.push_back({utime, local.T_local_base, static_cast<int>(nodes_.size()) - 1});
  return result;
}

void GraphSlam::releaseTrimmedSubmaps(const PoseGraphSnapshot& snapshot) {
  for (; num_trimmed_released_ < snapshot.trimmed_submaps.size(); ++num_trimmed_released_) {
    const auto id = static_cast<size_t>(snapshot.trimmed_submaps[num_trimmed_released_]);
    submaps_[id] = snapshot.submaps[id];
  }
}

Pose2 GraphSlam::T_global_node(const PoseGraphSnapshot& snapshot, int node) const {
  if (node < static_cast<int>(snapshot.T_global_node.size())) return snapshot.T_global_node[node];
  return snapshot.T_global_local * nodes_[node].T_local_node;
}

std::vector<TrajectoryPoint> GraphSlam::trajectory() const {
  const auto snapshot = pose_graph_.snapshot();
  std::vector<TrajectoryPoint> trajectory;
  trajectory.reserve(nodes_.size());
  for (size_t n = 0; n < nodes_.size(); ++n) {
    trajectory.push_back({nodes_[n].utime, T_global_node(*snapshot, static_cast<int>(n))});
  }
  return trajectory;
}

std::optional<Pose2> GraphSlam::poseAt(Utime utime) const {
  if (nodes_.empty() || scans_.empty()) return std::nullopt;
  auto it = std::lower_bound(scans_.begin(), scans_.end(), utime,
                             [](const ScanRecord& scan, Utime t) { return scan.utime < t; });
  if (it == scans_.end() || (it != scans_.begin() && utime - (it - 1)->utime < it->utime - utime)) --it;
  // The nearest node in time: the last one at or before the scan, or the one after it.
  int node = std::max(0, it->nearest_node);
  if (node + 1 < static_cast<int>(nodes_.size()) &&
      nodes_[node + 1].utime - it->utime < it->utime - nodes_[node].utime) {
    ++node;
  }
  const auto snapshot = pose_graph_.snapshot();
  const Pose2 correction = T_global_node(*snapshot, node) * nodes_[node].T_local_node.inverse();
  return correction * it->T_local_base;
}

OccupancyGrid GraphSlam::occupancyGrid() const {
  const auto snapshot = pose_graph_.snapshot();
  std::vector<Pose2> T_map_submap;
  for (size_t s = 0; s < submaps_.size(); ++s) {
    T_map_submap.push_back(s < snapshot->T_global_submap.size()
                               ? snapshot->T_global_submap[s]
                               : snapshot->T_global_local * submaps_[s]->T_local_submap());
  }
  return renderer_.render(submaps_, T_map_submap);
}

MapperStatus GraphSlam::status() const {
  const auto snapshot = pose_graph_.snapshot();
  MapperStatus status;
  status.num_scans = static_cast<int>(scans_.size());
  status.num_dropped_scans = num_dropped_scans_;
  status.num_scans_without_odometry = num_scans_without_odometry_;
  status.num_extra_predictions_taken = num_extra_predictions_taken_;
  status.num_extra_predictions_indistinct = num_extra_predictions_indistinct_;
  status.num_scan_to_scan_rejected = num_scan_to_scan_rejected_;
  status.num_nodes = static_cast<int>(nodes_.size());
  status.num_submaps = static_cast<int>(submaps_.size());
  status.num_constraints = snapshot->num_constraints;
  status.num_loop_closures = snapshot->num_loop_closures;
  status.num_loop_closures_dropped = snapshot->num_loop_closures_dropped;
  status.num_optimizations = snapshot->num_optimizations;
  status.num_loop_closure_grids_built = snapshot->num_loop_closure_grids_built;
  status.loop_closure_grids_mb = snapshot->loop_closure_grids_mb;
  status.num_submaps_trimmed = static_cast<int>(snapshot->trimmed_submaps.size());
  status.num_nodes_trimmed = snapshot->num_nodes_trimmed;
  status.last_optimization_s = snapshot->last_optimization_s;
  return status;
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
  num_trimmed_released_ = state.pose_graph.trimmed_submaps.size();  // the state holds their stubs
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
