#include "mapping/local_slam.h"

#include <algorithm>

#include "core/angles.h"

namespace cairn::mapping {

LocalSlam::LocalSlam(const LocalSlamOptions& options)
    : options_(options),
      real_time_matcher_(options.real_time_correlative_scan_matcher),
      ceres_matcher_(options.ceres_scan_matcher),
      scan_to_scan_matcher_(options.scan_to_scan_matcher),
      motion_filter_(options.motion_filter),
      active_submaps_(options.submaps) {}

LocalSlam::LocalSlam(const LocalSlamOptions& options, const MotionFilterState& motion_filter,
                     ActiveSubmaps active_submaps, std::optional<NodeScan> last_node)
    : LocalSlam(options) {
  last_node_ = std::move(last_node);
  motion_filter_ = MotionFilter(options.motion_filter, motion_filter);
  active_submaps_ = std::move(active_submaps);
}

RangeData LocalSlam::filterRanges(const RangeData& scan_base) const {
  RangeData filtered;
  filtered.origin = scan_base.origin;
  const float ray_length = static_cast<float>(options_.missing_data_ray_length_m);
  auto asMiss = [&](const Eigen::Vector2f& direction) {
    if (ray_length > 0.f) filtered.misses.push_back(scan_base.origin + ray_length * direction);
  };
  for (const auto& p : scan_base.returns) {
    const Eigen::Vector2f ray = p - scan_base.origin;
    const float range = ray.norm();
    if (!std::isfinite(range) || range < options_.min_range_m || range <= 0.f) continue;
    if (range > options_.max_range_m) {
      asMiss(ray / range);
    } else {
      filtered.returns.push_back(p);
    }
  }
  for (const auto& p : scan_base.misses) {
    const Eigen::Vector2f ray = p - scan_base.origin;
    const float range = ray.norm();
    if (std::isfinite(range) && range > 0.f) asMiss(ray / range);
  }
  filtered.returns = voxelFilter(filtered.returns, options_.voxel_filter_size_m);
  return filtered;
}

void LocalSlam::match(const Pose2& predicted_T_local_base, const std::vector<AlternativePrediction>& alternatives,
                      const PointCloud& points_base, LocalSlamResult* result) const {
  const Submap& submap = *active_submaps_.matchingSubmap();
  const Pose2 T_submap_local = submap.T_local_submap().inverse();
  const Pose2 predicted_T_submap_base = T_submap_local * predicted_T_local_base;
  Pose2 target = predicted_T_submap_base;  // Ceres's translation prior
  Pose2 initial = predicted_T_submap_base;
  if (options_.use_online_correlative_scan_matching) {
    const auto& window = options_.real_time_correlative_scan_matcher;
    ScanMatchResult coarse = real_time_matcher_.match(initial, points_base, submap.grid());
    const double prediction_score = coarse.found ? coarse.score : 0.0;
    for (const AlternativePrediction& alternative : alternatives) {
      const Pose2 delta = predicted_T_local_base.between(alternative.T_local_base);
      if (delta.translation().norm() < 0.5 * window.linear_search_window_m &&
          std::abs(delta.yaw()) < 0.5 * degToRad(window.angular_search_window_deg)) {
        continue;  // already covered by the search around the prediction
      }
      const Pose2 alternative_T_submap_base = T_submap_local * alternative.T_local_base;
      const ScanMatchResult other = real_time_matcher_.match(alternative_T_submap_base, points_base, submap.grid());
      if (!other.found || other.score <= prediction_score + alternative.min_score_gain || other.score <= coarse.score) {
        continue;
      }
      // A pose the search around the prediction could reach is not a reason to doubt it.
      const Pose2 from_prediction = predicted_T_submap_base.between(other.T_grid_node);
      if (from_prediction.translation().cwiseAbs().maxCoeff() <= window.linear_search_window_m &&
          std::abs(from_prediction.yaw()) <= degToRad(window.angular_search_window_deg)) {
        continue;
      }
      // The scan must also tell the guess from the poses halfway back to the prediction and
      // as far beyond it, or the gain is noise along a line the scan cannot resolve.
      const Eigen::Vector2d half = 0.5 * (other.T_grid_node.translation() - predicted_T_submap_base.translation());
      const auto shifted = [&](double sign) {
        return meanProbability(submap.grid(), points_base,
                               Pose2(other.T_grid_node.translation() + sign * half, other.T_grid_node.yaw()));
      };
      const double at = meanProbability(submap.grid(), points_base, other.T_grid_node);
      if (at - std::max(shifted(1.0), shifted(-1.0)) < options_.extra_predictions.min_distinctness) {
        ++result->extra_predictions_indistinct;
        continue;
      }
      result->extra_prediction_taken = true;
      coarse = other;
      target = other.T_grid_node;  // the prediction is not trusted: Ceres is not pulled back to it
    }
    initial = coarse.found ? coarse.T_grid_node : target;
    result->match_score = coarse.score;
  }
  const CeresScanMatchResult fine =
      ceres_matcher_.match(target.translation(), initial, points_base, submap.grid());
  result->T_local_base = submap.T_local_submap() * fine.T_grid_node;
}

LocalSlamResult LocalSlam::addScan(Utime utime, const RangeData& scan_base, const Pose2& predicted_T_local_base,
                                   const std::vector<AlternativePrediction>& alternatives) {
  LocalSlamResult result;
  result.T_local_base = predicted_T_local_base;
  const RangeData filtered = filterRanges(scan_base);
  if (filtered.returns.empty()) return result;
  const PointCloud points = adaptiveVoxelFilter(filtered.returns, options_.adaptive_voxel_filter);
  if (active_submaps_.matchingSubmap() != nullptr) {
    match(predicted_T_local_base, alternatives, points, &result);
  }
  result.matched = true;
  if (motion_filter_.isSimilar(utime, result.T_local_base)) return result;

  NodeInsertion insertion;
  insertion.utime = utime;
  insertion.T_local_node = result.T_local_base;
  insertion.points_node = adaptiveVoxelFilter(filtered.returns, options_.loop_closure_adaptive_voxel_filter);
  if (options_.scan_to_scan_matcher.enabled) {
    if (last_node_) {
      const auto matched = scan_to_scan_matcher_.match(last_node_->returns, filtered.returns,
                                                       last_node_->T_local_node.between(result.T_local_base));
      if (matched) {
        insertion.T_previous_node = matched->T_reference_scan;
      } else {
        result.scan_to_scan_rejected = true;
      }
    }
    last_node_ = NodeScan{result.T_local_base, filtered.returns};
  }
  for (const auto& submap : active_submaps_.insert(transformRangeData(filtered, result.T_local_base))) {
    insertion.submaps.push_back(submap);
    insertion.finished.push_back(submap->finished());
  }
  result.insertion = std::move(insertion);
  return result;
}

}  // namespace cairn::mapping
