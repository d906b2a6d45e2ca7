#include "mapping/constraint_builder.h"

namespace cairn::mapping {

bool ConstraintBuilder::sample(const Submap& submap, const Pose2& T_global_submap, const Pose2& T_global_node) {
  if ((T_global_node.translation() - T_global_submap.translation()).norm() > options_.max_constraint_distance_m) {
    return false;
  }
  auto it = per_submap_.try_emplace(submap.id(), PerSubmap{FixedRatioSampler(options_.sampling_ratio), nullptr}).first;
  return it->second.sampler.pulse();
}

const FastCorrelativeScanMatcher* ConstraintBuilder::matcherFor(const Submap& submap) {
  auto it = per_submap_.try_emplace(submap.id(), PerSubmap{FixedRatioSampler(options_.sampling_ratio), nullptr}).first;
  PerSubmap& state = it->second;
  if (!state.matcher) {
    state.matcher = std::make_unique<FastCorrelativeScanMatcher>(submap.grid(), options_.fast_correlative_scan_matcher);
    ++num_matchers_built_;
  }
  state.last_used = ++use_clock_;
  ++num_searches_;
  return state.matcher.get();
}

size_t ConstraintBuilder::matcherBytes() const {
  size_t bytes = 0;
  for (const auto& [id, state] : per_submap_) bytes += state.matcher ? state.matcher->memoryBytes() : 0;
  return bytes;
}

void ConstraintBuilder::trimMatchers() {
  for (size_t bytes = matcherBytes(); bytes > max_matcher_bytes_;) {
    PerSubmap* oldest = nullptr;
    for (auto& [id, state] : per_submap_) {
      if (state.matcher && (oldest == nullptr || state.last_used < oldest->last_used)) oldest = &state;
    }
    if (oldest == nullptr) return;
    bytes -= oldest->matcher->memoryBytes();
    oldest->matcher.reset();
  }
}

const FastCorrelativeScanMatcher* ConstraintBuilder::prepare(const Submap& submap, const Pose2& T_global_submap,
                                                             const Pose2& T_global_node) {
  return sample(submap, T_global_submap, T_global_node) ? matcherFor(submap) : nullptr;
}

std::optional<LoopClosure> ConstraintBuilder::match(const FastCorrelativeScanMatcher& matcher, const Submap& submap,
                                                    const Pose2& initial_T_submap_node,
                                                    const PointCloud& points_node) const {
  const ScanMatchResult coarse =
      matcher.match(initial_T_submap_node, points_node, options_.min_score, options_.angular_step_range_m);
  if (!coarse.found) return std::nullopt;
  const CeresScanMatchResult refined = CeresScanMatcher(options_.ceres_scan_matcher)
                                           .match(coarse.T_grid_node.translation(), coarse.T_grid_node, points_node,
                                                  submap.grid());
  return LoopClosure{refined.T_grid_node, coarse.score};
}

std::optional<LoopClosure> ConstraintBuilder::search(const Submap& submap, const Pose2& T_global_submap,
                                                     const PointCloud& points_node, const Pose2& T_global_node) {
  const FastCorrelativeScanMatcher* matcher = prepare(submap, T_global_submap, T_global_node);
  if (matcher == nullptr) return std::nullopt;
  return match(*matcher, submap, T_global_submap.between(T_global_node), points_node);
}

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

}  // namespace cairn::mapping
