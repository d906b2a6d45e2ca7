#include "mapping/fast_correlative_scan_matcher.h"

#include <algorithm>
#include <array>

#include "core/angles.h"

namespace cairn::mapping {

FastCorrelativeScanMatcher::FastCorrelativeScanMatcher(const ProbabilityGrid& grid,
                                                       const FastCorrelativeScanMatcherOptions& options)
    : grid_(grid), options_(options), stack_(grid, options.branch_and_bound_depth) {}

void FastCorrelativeScanMatcher::score(const Scans& scans, int level, double prune_at, Candidate* begin,
                                       Candidate* end) const {
  const PrecomputationGrid& bound = stack_.at(level);
  for (Candidate* candidate = begin; candidate != end; ++candidate) {
    const int k = candidate->scan_index;
    const size_t n = scans.cells[k].size();
    const int64_t sum = bound.sum(scans.cells[k], scans.flat[k], scans.lo[k], scans.hi[k], candidate->x_offset,
                                  candidate->y_offset, bound.sumAbove(prune_at, n) - 2);
    candidate->score = bound.toScore(sum, n);
  }
  // Ties in a fixed order, so that the result does not depend on how the sort meets them.
  std::sort(begin, end, [](const Candidate& a, const Candidate& b) {
    if (a.score != b.score) return a.score > b.score;
    if (a.scan_index != b.scan_index) return a.scan_index < b.scan_index;
    if (a.x_offset != b.x_offset) return a.x_offset < b.x_offset;
    return a.y_offset < b.y_offset;
  });
}

FastCorrelativeScanMatcher::Candidate FastCorrelativeScanMatcher::branchAndBound(
    const Scans& scans, const SearchWindow& window, const Candidate* begin, const Candidate* end, int level,
    double min_score) const {
  if (level == 0) return begin == end ? Candidate{0, 0, 0, min_score} : *begin;
  Candidate best{0, 0, 0, min_score};
  const int half = 1 << (level - 1);
  for (const Candidate* candidate = begin; candidate != end; ++candidate) {
    if (candidate->score <= best.score) break;
    std::array<Candidate, 4> children;
    int num_children = 0;
    for (int dx : {0, half}) {
      if (candidate->x_offset + dx > window.linear_bound) break;
      for (int dy : {0, half}) {
        if (candidate->y_offset + dy > window.linear_bound) break;
        children[num_children++] = {candidate->scan_index, candidate->x_offset + dx, candidate->y_offset + dy, 0.0};
      }
    }
    score(scans, level - 1, best.score, children.data(), children.data() + num_children);
    const Candidate child =
        branchAndBound(scans, window, children.data(), children.data() + num_children, level - 1, best.score);
    if (child.score > best.score) best = child;
  }
  return best;
}

ScanMatchResult FastCorrelativeScanMatcher::match(const Pose2& initial_T_grid_node, const PointCloud& points_node,
                                                  double min_score, double angular_step_range_m) const {
  ScanMatchResult result;
  result.T_grid_node = initial_T_grid_node;
  if (points_node.empty()) return result;
  const SearchWindow window = makeSearchWindow(options_.linear_search_window_m,
                                               degToRad(options_.angular_search_window_deg), points_node,
                                               grid_.resolution(), angular_step_range_m);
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
    std::vector<int32_t> flat;
    flat.reserve(scan.size());
    for (const auto& cell : scan) flat.push_back(cell.y() * stack_.stride() + cell.x());
    scans.flat.push_back(std::move(flat));
  }
  const int top = stack_.depth() - 1;
  const int step = 1 << top;
  std::vector<Candidate> candidates;
  for (int k = 0; k < window.numScans(); ++k) {
    for (int x = -window.linear_bound; x <= window.linear_bound; x += step) {
      for (int y = -window.linear_bound; y <= window.linear_bound; y += step) candidates.push_back({k, x, y, 0.0});
    }
  }
  score(scans, top, min_score, candidates.data(), candidates.data() + candidates.size());
  const Candidate best =
      branchAndBound(scans, window, candidates.data(), candidates.data() + candidates.size(), top, min_score);
  if (best.score <= min_score) return result;
  result.found = true;
  result.score = best.score;
  result.T_grid_node =
      candidatePose(initial_T_grid_node, window, best.scan_index, best.x_offset, best.y_offset, grid_.resolution());
  return result;
}

}  // namespace cairn::mapping
