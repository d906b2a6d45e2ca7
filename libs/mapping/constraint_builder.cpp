#include "mapping/constraint_builder.h"

namespace cairn::mapping {

std::optional<LoopClosure> ConstraintBuilder::search(const Submap& submap, const Pose2& T_global_submap,
                                                     const PointCloud& points_node, const Pose2& T_global_node) {
  if ((T_global_node.translation() - T_global_submap.translation()).norm() > options_.max_constraint_distance_m) {
    return std::nullopt;
  }
  auto it = per_submap_.try_emplace(submap.id(), PerSubmap{FixedRatioSampler(options_.sampling_ratio), nullptr}).first;
  PerSubmap& state = it->second;
  if (!state.sampler.pulse()) return std::nullopt;
  if (!state.matcher) {
    state.matcher = std::make_unique<FastCorrelativeScanMatcher>(submap.grid(), options_.fast_correlative_scan_matcher);
  }
  ++num_searches_;
  const Pose2 initial_T_submap_node = T_global_submap.between(T_global_node);
  const ScanMatchResult match = state.matcher->match(initial_T_submap_node, points_node, options_.min_score);
  if (!match.found) return std::nullopt;
  const CeresScanMatchResult refined = CeresScanMatcher(options_.ceres_scan_matcher)
                                           .match(match.T_grid_node.translation(), match.T_grid_node, points_node,
                                                  submap.grid());
  return LoopClosure{refined.T_grid_node, match.score};
}

}  // namespace cairn::mapping
