#include "mapping/fast_correlative_scan_matcher.h"

#include <algorithm>

#include "core/angles.h"

namespace cairn::mapping {

FastCorrelativeScanMatcher::FastCorrelativeScanMatcher(const ProbabilityGrid& grid,
                                                       const FastCorrelativeScanMatcherOptions& options)
    : grid_(grid), options_(options), stack_(grid, options.branch_and_bound_depth) {}

void FastCorrelativeScanMatcher::score(const Scans& scans, int level, std::vector<Candidate>* candidates) const {
  const PrecomputationGrid& bound = stack_.at(level);
  for (auto& candidate : *candidates) {
    const int k = candidate.scan_index;
    const int64_t sum = bound.sum(scans.cells[k], scans.lo[k], scans.hi[k], candidate.x_offset, candidate.y_offset);
    candidate.score = bound.toScore(sum, scans.cells[k].size());
  }
  std::sort(candidates->begin(), candidates->end(),
            [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
}

FastCorrelativeScanMatcher::Candidate FastCorrelativeScanMatcher::branchAndBound(
    const Scans& scans, const SearchWindow& window, std::vector<Candidate> candidates, int level,
    double min_score) const {
  if (level == 0) return candidates.empty() ? Candidate{0, 0, 0, min_score} : candidates.front();
  Candidate best{0, 0, 0, min_score};
  const int half = 1 << (level - 1);
  for (const auto& candidate : candidates) {
    if (candidate.score <= best.score) break;
    std::vector<Candidate> children;
    for (int dx : {0, half}) {
      if (candidate.x_offset + dx > window.linear_bound) break;
      for (int dy : {0, half}) {
        if (candidate.y_offset + dy > window.linear_bound) break;
        children.push_back({candidate.scan_index, candidate.x_offset + dx, candidate.y_offset + dy, 0.0});
      }
    }
    score(scans, level - 1, &children);
    const Candidate child = branchAndBound(scans, window, std::move(children), level - 1, best.score);
    if (child.score > best.score) best = child;
  }
  return best;
}

ScanMatchResult FastCorrelativeScanMatcher::match(const Pose2& initial_T_grid_node, const PointCloud& points_node,
                                                  double min_score) const {
  ScanMatchResult result;
  result.T_grid_node = initial_T_grid_node;
  if (points_node.empty()) return result;
  const SearchWindow window = makeSearchWindow(options_.linear_search_window_m,
                                               degToRad(options_.angular_search_window_deg), points_node,
                                               grid_.resolution());
  Scans scans;
  scans.cells = discretizeScans(grid_, points_node, initial_T_grid_node, window);
  for (const auto& scan : scans.cells) {
    Eigen::Array2i lo = scan.front();
    Eigen::Array2i hi = scan.front();
    for (const auto& cell : scan) {
      lo = lo.min(cell);
      hi = hi.max(cell);
    }
    scans.lo.push_back(lo);
    scans.hi.push_back(hi);
  }
  const int top = stack_.depth() - 1;
  const int step = 1 << top;
  std::vector<Candidate> candidates;
  for (int k = 0; k < window.numScans(); ++k) {
    for (int x = -window.linear_bound; x <= window.linear_bound; x += step) {
      for (int y = -window.linear_bound; y <= window.linear_bound; y += step) candidates.push_back({k, x, y, 0.0});
    }
  }
  score(scans, top, &candidates);
  const Candidate best = branchAndBound(scans, window, std::move(candidates), top, min_score);
  if (best.score <= min_score) return result;
  result.found = true;
  result.score = best.score;
  result.T_grid_node =
      candidatePose(initial_T_grid_node, window, best.scan_index, best.x_offset, best.y_offset, grid_.resolution());
  return result;
}

}  // namespace cairn::mapping
