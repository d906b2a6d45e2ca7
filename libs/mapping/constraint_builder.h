#pragma once

#include <map>
#include <memory>
#include <optional>

#include "mapping/ceres_scan_matcher.h"
#include "mapping/fast_correlative_scan_matcher.h"
#include "mapping/fixed_ratio_sampler.h"
#include "mapping/submap.h"

namespace cairn::mapping {

// Cartographer's 2D constraint-builder defaults.
struct ConstraintBuilderOptions {
  double sampling_ratio = 0.3;
  double max_constraint_distance_m = 15.0;
  double min_score = 0.55;
  double loop_closure_translation_weight = 1.1e4;
  double loop_closure_rotation_weight = 1e5;
  // Budgets on the sampled searches (0: none). Cartographer searches every finished submap in
  // reach, so a place visited k times costs k times more per node and per finished submap:
  // quadratic in the length of a log that keeps revisiting (Intel). A node searches at most
  // this many of its sampled submaps (spread over them, shifted from node to node), and a
  // newly finished submap at most this many of its sampled older nodes (spread over time).
  int max_searches_per_node = 2;
  int max_searches_per_finished_submap = 40;
  // Branch and bound's rotations are one step apart that moves a point at this range by one
  // cell (0: the farthest point, as Cartographer). Ceres then refines the angle; fewer
  // rotations make every search cheaper in proportion.
  double angular_step_range_m = 8.0;
  FastCorrelativeScanMatcherOptions fast_correlative_scan_matcher;
  CeresScanMatcherOptions ceres_scan_matcher{20.0, 10.0, 1.0, 10};
  template <class V> void visit(V& v) {
    v("sampling_ratio", sampling_ratio, options::Range(0.0, 1.0));
    v("max_constraint_distance_m", max_constraint_distance_m, options::AtLeast(0.0));
    v("min_score", min_score, options::Range(0.0, 1.0));
    v("loop_closure_translation_weight", loop_closure_translation_weight, options::AtLeast(0.0));
    v("loop_closure_rotation_weight", loop_closure_rotation_weight, options::AtLeast(0.0));
    v("max_searches_per_node", max_searches_per_node, options::AtLeast(0));
    v("max_searches_per_finished_submap", max_searches_per_finished_submap, options::AtLeast(0));
    v("angular_step_range_m", angular_step_range_m, options::AtLeast(0.0));
    v("fast_correlative_scan_matcher", fast_correlative_scan_matcher);
    v("ceres_scan_matcher", ceres_scan_matcher);
  }
};

// One submap's loop-closure sampling counters, for saving and restoring them.
struct SubmapSamplerCounts {
  int submap = 0;
  long num_pulses = 0;
  long num_samples = 0;
};

struct LoopClosure {
  Pose2 T_submap_node;
  double score = 0.0;
};

// Looks for loop closures between scan nodes and finished submaps: sampled per submap,
// within a distance of the current estimate, by branch and bound then Ceres refinement.
// Keeps one set of precomputed grids per submap it has searched.
class ConstraintBuilder {
 public:
  // max_matcher_bytes: the precomputed grids held at most (trimMatchers).
  explicit ConstraintBuilder(const ConstraintBuilderOptions& options, size_t max_matcher_bytes = kMaxMatcherBytes)
      : options_(options), max_matcher_bytes_(max_matcher_bytes) {}

  // `submap` must be finished. The guesses are the current global estimates.
  std::optional<LoopClosure> search(const Submap& submap, const Pose2& T_global_submap, const PointCloud& points_node,
                                    const Pose2& T_global_node);

  // search() in two parts, so that many searches can run at once: prepare() is serial
  // (distance gate, sampling, the submap's precomputed grids) and returns the matcher to
  // use, or null to skip; match() is const and safe to call from several threads.
  const FastCorrelativeScanMatcher* prepare(const Submap& submap, const Pose2& T_global_submap,
                                            const Pose2& T_global_node);
  // prepare() in two steps, for choosing among sampled searches before running them:
  // sample() is the distance gate and the submap's sampler; matcherFor() counts a search
  // and returns the submap's matcher, building its grids the first time.
  bool sample(const Submap& submap, const Pose2& T_global_submap, const Pose2& T_global_node);
  const FastCorrelativeScanMatcher* matcherFor(const Submap& submap);
  std::optional<LoopClosure> match(const FastCorrelativeScanMatcher& matcher, const Submap& submap,
                                   const Pose2& initial_T_submap_node, const PointCloud& points_node) const;
  int numSearches() const { return num_searches_; }
  // The precomputed grids are a cache: rebuilt from the submap when needed again, so dropping
  // them changes no result. Drops the least recently used ones beyond max_matcher_bytes; call
  // it only when no matcher returned by matcherFor() is in use. A node's searches reach only
  // submaps within max_constraint_distance_m, so in a large building the recently used ones
  // are the ones needed again (bench/mapping_scale has how often grids were rebuilt).
  void trimMatchers();
  // A submap the pose graph trimmed: its sampler and grids go, and it is never searched again.
  void forget(int submap) { per_submap_.erase(submap); }
  static constexpr size_t kMaxMatcherBytes = size_t{256} << 20;
  int numMatchersBuilt() const { return num_matchers_built_; }
  size_t matcherBytes() const;  // of the matchers held

  // Persistence (map_state.h): the sampling counters of every submap searched so far and the
  // search count; the precomputed grids are rebuilt when next needed.
  std::vector<SubmapSamplerCounts> samplerCounts() const;
  void restoreCounters(const std::vector<SubmapSamplerCounts>& counts, int num_searches);

 private:
  struct PerSubmap {
    FixedRatioSampler sampler;
    std::unique_ptr<FastCorrelativeScanMatcher> matcher;
    long last_used = 0;  // use_clock_ at the last matcherFor()
  };

  ConstraintBuilderOptions options_;
  size_t max_matcher_bytes_;
  std::map<int, PerSubmap> per_submap_;
  int num_searches_ = 0;
  long use_clock_ = 0;
  int num_matchers_built_ = 0;
};

}  // namespace cairn::mapping
