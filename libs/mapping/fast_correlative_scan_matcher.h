#pragma once

#include "mapping/precomputation_grid.h"
#include "mapping/search_window.h"

namespace cairn::mapping {

// Cartographer's 2D constraint-builder defaults: 7 m, 30 degrees, depth 7.
struct FastCorrelativeScanMatcherOptions {
  double linear_search_window_m = 7.0;
  double angular_search_window_deg = 30.0;
  int branch_and_bound_depth = 7;
  template <class V> void visit(V& v) {
    v("linear_search_window_m", linear_search_window_m, options::Range(0.0, 100.0));
    v("angular_search_window_deg", angular_search_window_deg, options::Range(0.0, 180.0));
    v("branch_and_bound_depth", branch_and_bound_depth, options::Range(1, 12));
  }
};

// Branch-and-bound correlative matching (Hess et al. 2016) over precomputed grids of
// maxima: finds the best pose in a large window without scoring every candidate. Builds
// its grids once from a grid that must not change afterwards (a finished submap).
class FastCorrelativeScanMatcher {
 public:
  FastCorrelativeScanMatcher(const ProbabilityGrid& grid, const FastCorrelativeScanMatcherOptions& options);

  // The best pose in the window around the initial one, if its score reaches min_score.
  // angular_step_range_m: see makeSearchWindow (0: the farthest point sets the step).
  ScanMatchResult match(const Pose2& initial_T_grid_node, const PointCloud& points_node, double min_score,
                        double angular_step_range_m = 0.0) const;
  size_t memoryBytes() const { return stack_.memoryBytes(); }  // the precomputed grids

 private:
  struct Candidate {
    int scan_index;
    int x_offset;
    int y_offset;
    double score;
  };
  struct Scans {
    std::vector<DiscreteScan> cells;
    std::vector<std::vector<int32_t>> flat;  // the cells as offsets into the grids' flat arrays
    std::vector<Eigen::Array2i> lo;          // bounding box of each scan's cells
    std::vector<Eigen::Array2i> hi;
  };
  // Scores and sorts candidates (best first). One that cannot score above `prune_at` may get
  // any score up to prune_at instead of its own: branch and bound drops it either way.
  void score(const Scans& scans, int level, double prune_at, Candidate* begin, Candidate* end) const;
  Candidate branchAndBound(const Scans& scans, const SearchWindow& window, const Candidate* begin,
                           const Candidate* end, int level, double min_score) const;

  const ProbabilityGrid& grid_;
  FastCorrelativeScanMatcherOptions options_;
  PrecomputationGridStack stack_;
};

}  // namespace cairn::mapping
