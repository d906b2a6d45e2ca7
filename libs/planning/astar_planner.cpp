#include "planning/astar_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "planning/stopwatch.h"

namespace cairn::planning {
namespace {

constexpr float kSqrt2 = 1.41421356f;
constexpr float kTieBreak = 1.001f;  // among equal-cost cells the one nearer the goal first

constexpr float kBucketWidth = 0.05f;  // in cells of cost: the open list's resolution

// The open list as buckets of f (Dial's queue): O(1) push and pop instead of a heap's
// log n with a cache miss per level. Cells within one bucket come out last in, first
// out (the most recent, usually nearer the goal, first); a cell whose f is below the
// bucket being emptied (the 0.1 % tie-break makes the heuristic a hair inconsistent)
// joins that bucket. So the goal is reached at most one bucket width (0.05 cells of
// cost) above the cheapest cost A* with an exact heap would find.
class BucketQueue {
 public:
  void clear() {
    for (size_t b = cursor_; b <= top_ && b < buckets_.size(); ++b) buckets_[b].clear();
    cursor_ = top_ = 0;
  }
  void push(float f, int32_t index) {
    const size_t b = std::max(cursor_, static_cast<size_t>(f / kBucketWidth));
    if (b >= buckets_.size()) buckets_.resize(b + b / 2 + 16);
    buckets_[b].push_back(index);
    top_ = std::max(top_, b);
  }
  bool pop(int32_t* index) {
    while (cursor_ <= top_ && buckets_[cursor_].empty()) ++cursor_;
    if (cursor_ > top_ || cursor_ >= buckets_.size()) return false;
    *index = buckets_[cursor_].back();
    buckets_[cursor_].pop_back();
    return true;
  }

 private:
  std::vector<std::vector<int32_t>> buckets_{std::vector<int32_t>()};
  size_t cursor_ = 0, top_ = 0;
};

float octile(int dx, int dy) {
  const int a = std::abs(dx), b = std::abs(dy);
  return static_cast<float>(std::max(a, b)) + (kSqrt2 - 1.0f) * static_cast<float>(std::min(a, b));
}

}  // namespace

// Per-cell state of one search, together so that a neighbour is one cache miss:
// state == generation means open (g and parent valid), generation + 1 closed, anything
// else untouched.
struct AStarCell {
  uint32_t state;
  float g;
  int32_t parent;
};

struct AStarPlanner::Workspace {
  uint32_t generation = 0;
  std::vector<AStarCell> cells;
  BucketQueue open_list;
  int64_t expansions = 0;

  void begin(size_t count) {
    if (cells.size() != count || generation >= std::numeric_limits<uint32_t>::max() - 4) {
      cells.assign(count, AStarCell{0, 0.0f, -1});
      generation = 0;
    }
    generation += 2;
    open_list.clear();
    expansions = 0;
  }
};

AStarPlanner::AStarPlanner(GlobalPlannerOptions options)
    : SearchPlanner("astar", std::move(options)), workspace_(std::make_unique<Workspace>()) {}
AStarPlanner::~AStarPlanner() = default;

int64_t AStarPlanner::lastExpansions() const { return workspace_->expansions; }

PlanStatus AStarPlanner::search(const Traversability& traversable, const Eigen::Vector2d& start,
                                const Eigen::Vector2d& goal, Path2* path) const {
  const Stopwatch clock;
  const Costmap& costmap = traversable.costmap();
  int sx = 0, sy = 0, gx = 0, gy = 0;
  costmap.toCell(start, &sx, &sy);
  costmap.toCell(goal, &gx, &gy);
  const int w = costmap.width(), h = costmap.height();
  Workspace& ws = *workspace_;
  ws.begin(static_cast<size_t>(w) * static_cast<size_t>(h));
  const uint32_t open = ws.generation, closed = ws.generation + 1;
  const float weight = static_cast<float>(options().cost_weight) / Costmap::kMaxBand;
  const float h_scale = kTieBreak * static_cast<float>(options().astar_heuristic_weight);
  const uint8_t max_cost = static_cast<uint8_t>(options().max_cost);
  const int goal_index = gy * w + gx, start_index = sy * w + sx;

  // Relaxes the edge from cell `from` (cost so far g_from) to (nx, ny) of step length len.
  const uint8_t* costs = costmap.costs();
  AStarCell* cells = ws.cells.data();
  const auto relax = [&](int from, float g_from, int nx, int ny, float len) {
    const int n = ny * w + nx;
    AStarCell& cell = cells[n];
    if (cell.state == closed) return;
    const uint8_t cost = costs[n];
    if (cost > max_cost && !traversable.cell(nx, ny)) return;
    const float g_new = g_from + len * (1.0f + weight * static_cast<float>(cost));
    if (cell.state == open && g_new >= cell.g) return;
    cell = {open, g_new, from};
    ws.open_list.push(g_new + h_scale * octile(gx - nx, gy - ny), n);
  };

  cells[start_index] = {open, 0.0f, -1};
  ws.open_list.push(0.0f, start_index);
  int32_t index = 0;
  while (ws.open_list.pop(&index)) {
    AStarCell& here = cells[index];
    if (here.state == closed) continue;  // a stale entry: the cell was expanded at a lower cost
    here.state = closed;
    if (index == goal_index) {
      for (int i = goal_index; i != -1; i = cells[i].parent) path->push_back(costmap.cellCenter(i % w, i / w));
      std::reverse(path->begin(), path->end());
      path->front() = start;
      path->back() = goal;
      return PlanStatus::kSolved;
    }
    if (++ws.expansions % 4096 == 0 && clock.seconds() > options().timeout_s) return PlanStatus::kTimeout;
    const int x = index % w, y = index / w;
    const float g_here = here.g;
    const bool left = x > 0, right = x + 1 < w, down = y > 0, up = y + 1 < h;
    if (left) relax(index, g_here, x - 1, y, 1.0f);
    if (right) relax(index, g_here, x + 1, y, 1.0f);
    if (down) relax(index, g_here, x, y - 1, 1.0f);
    if (up) relax(index, g_here, x, y + 1, 1.0f);
    if (left && down) relax(index, g_here, x - 1, y - 1, kSqrt2);
    if (right && down) relax(index, g_here, x + 1, y - 1, kSqrt2);
    if (left && up) relax(index, g_here, x - 1, y + 1, kSqrt2);
    if (right && up) relax(index, g_here, x + 1, y + 1, kSqrt2);
  }
  return PlanStatus::kNoPath;
}

}  // namespace cairn::planning
