#include "mapping/pose_graph.h"

#include <algorithm>
#include <atomic>
#include <chrono>

#include "mapping/map_state.h"

namespace cairn::mapping {

PoseGraph::PoseGraph(const PoseGraphOptions& options)
    : options_(options),
      constraint_builder_(options.constraint_builder),
      snapshot_(std::make_shared<PoseGraphSnapshot>()) {
  if (lagged()) history_.emplace_back(0, snapshot_);
  if (options_.run_in_background || lagged()) worker_ = std::thread([this] { workerLoop(); });
}

PoseGraph::~PoseGraph() {
  {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    stop_ = true;
  }
  queue_changed_.notify_all();
  if (worker_.joinable()) worker_.join();
}

void PoseGraph::addNode(NodeInsertion insertion) {
  if (!options_.run_in_background && !lagged()) {
    process(Work{std::move(insertion), false});
    return;
  }
  {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    queue_.push_back(Work{std::move(insertion), false});
  }
  ++num_added_;
  queue_changed_.notify_all();
}

void PoseGraph::runFinalOptimization() {
  if (!options_.run_in_background && !lagged()) {
    process(Work{{}, true});
    return;
  }
  std::unique_lock<std::mutex> lock(queue_mutex_);
  queue_.push_back(Work{{}, true});
  queue_changed_.notify_all();
  queue_changed_.wait(lock, [this] { return queue_.empty() && !busy_; });
  synced_until_ = num_added_;
}

std::shared_ptr<const PoseGraphSnapshot> PoseGraph::snapshot() const {
  if (!lagged()) {
    std::lock_guard<std::mutex> lock(snapshot_mutex_);
    return snapshot_;
  }
  // What the worker published after processing `target` nodes, whatever it has done since.
  const long target = std::max(synced_until_, num_added_ - options_.deterministic_lag_nodes);
  {
    std::unique_lock<std::mutex> lock(queue_mutex_);
    queue_changed_.wait(lock, [&] { return num_processed_ >= target; });
  }
  // Keys do not decrease: keep the last entry at or below target (a final optimisation's
  // comes after the node's own).
  std::lock_guard<std::mutex> lock(snapshot_mutex_);
  while (history_.size() > 1 && history_[1].first <= target) history_.pop_front();
  return history_.front().second;
}

void PoseGraph::workerLoop() {
  std::unique_lock<std::mutex> lock(queue_mutex_);
  while (true) {
    queue_changed_.wait(lock, [this] { return stop_ || !queue_.empty(); });
    if (queue_.empty()) return;  // stopping with nothing left to do
    Work work = std::move(queue_.front());
    queue_.pop_front();
    busy_ = true;
    const bool node = !work.final_optimization;
    lock.unlock();
    process(std::move(work));
    lock.lock();
    if (node) ++num_processed_;
    busy_ = false;
    queue_changed_.notify_all();
  }
}

void PoseGraph::process(Work work) {
  if (work.final_optimization) {
    optimize(options_.max_num_final_iterations);
    publish();
    return;
  }
  addNodeToGraph(std::move(work.insertion));
  ++num_worker_nodes_;
  if (options_.optimize_every_n_nodes > 0 && ++nodes_since_optimization_ >= options_.optimize_every_n_nodes) {
    optimize(options_.optimization.max_num_iterations);
    publish();
  }
}

void PoseGraph::addNodeToGraph(NodeInsertion insertion) {
  const int node_index = static_cast<int>(nodes_.size());
  NodeState node{insertion.utime, insertion.T_local_node, T_global_local_ * insertion.T_local_node,
                 std::move(insertion.points_node), {}, insertion.T_previous_node, false};
  std::vector<int> newly_finished;
  for (size_t k = 0; k < insertion.submaps.size(); ++k) {
    const auto& submap = insertion.submaps[k];
    const int id = submap->id();
    if (id == static_cast<int>(submaps_.size())) {
      submaps_.push_back({submap, T_global_local_ * submap->T_local_submap(), false, false});
    }
    node.submaps.push_back(id);
    constraints_.push_back({id, node_index, submap->T_local_submap().between(node.T_local_node), false});
    if (insertion.finished[k] && !submaps_[id].finished) {
      submaps_[id].finished = true;
      newly_finished.push_back(id);
    }
  }
  nodes_.push_back(std::move(node));
  // The new node against finished submaps it is not part of, then newly finished submaps
  // against older nodes, as Cartographer does; each within its budget.
  const auto& builder_options = options_.constraint_builder;
  std::vector<std::pair<int, int>> pairs;  // (submap, node)
  std::vector<std::pair<int, int>> sampled;
  for (int s = 0; s < static_cast<int>(submaps_.size()); ++s) {
    const auto& own = nodes_.back().submaps;
    if (submaps_[s].finished && !submaps_[s].trimmed && std::find(own.begin(), own.end(), s) == own.end() &&
        constraint_builder_.sample(*submaps_[s].submap, submaps_[s].T_global_submap, nodes_.back().T_global_node)) {
      sampled.emplace_back(s, node_index);
    }
  }
  // Shifted by the node index, so that consecutive nodes search different submaps.
  spreadWithinBudget(sampled, builder_options.max_searches_per_node, node_index, &pairs);
  for (int s : newly_finished) {
    sampled.clear();
    for (int n = 0; n < node_index; ++n) {
      const auto& own = nodes_[n].submaps;
      if (!nodes_[n].trimmed && std::find(own.begin(), own.end(), s) == own.end() &&
          constraint_builder_.sample(*submaps_[s].submap, submaps_[s].T_global_submap, nodes_[n].T_global_node)) {
        sampled.emplace_back(s, n);
      }
    }
    spreadWithinBudget(sampled, builder_options.max_searches_per_finished_submap, 0, &pairs);
  }
  searchLoopClosures(pairs);
}

void PoseGraph::spreadWithinBudget(const std::vector<std::pair<int, int>>& sampled, int budget, int shift,
                                   std::vector<std::pair<int, int>>* pairs) {
  const int m = static_cast<int>(sampled.size());
  if (budget <= 0 || m <= budget) {
    pairs->insert(pairs->end(), sampled.begin(), sampled.end());
    return;
  }
  // budget picks evenly spaced over the m sampled pairs, in their order.
  std::vector<int> picks;
  for (int k = 0; k < budget; ++k) picks.push_back(static_cast<int>((static_cast<int64_t>(k) * m / budget + shift) % m));
  std::sort(picks.begin(), picks.end());
  for (int pick : picks) pairs->push_back(sampled[pick]);
}

void PoseGraph::searchLoopClosures(const std::vector<std::pair<int, int>>& pairs) {
  // The pairs are gated and sampled already (serially); match on several threads, then add
  // the closures in the order of `pairs`: the result does not depend on the number of threads.
  struct Search {
    int submap, node;
    const FastCorrelativeScanMatcher* matcher;
    std::optional<LoopClosure> closure;
  };
  std::vector<Search> searches;
  for (const auto& [s, n] : pairs) searches.push_back({s, n, constraint_builder_.matcherFor(*submaps_[s].submap), std::nullopt});
  std::atomic<size_t> next{0};
  const auto work = [&] {
    for (size_t k = next++; k < searches.size(); k = next++) {
      Search& search = searches[k];
      const SubmapState& submap = submaps_[search.submap];
      const NodeState& node = nodes_[search.node];
      search.closure = constraint_builder_.match(*search.matcher, *submap.submap,
                                                 submap.T_global_submap.between(node.T_global_node), node.points);
    }
  };
  const size_t num_threads = std::min<size_t>(static_cast<size_t>(options_.loop_closure_threads), searches.size());
  std::vector<std::thread> helpers;
  for (size_t t = 1; t < num_threads; ++t) helpers.emplace_back(work);
  work();
  for (auto& helper : helpers) helper.join();
  for (const Search& search : searches) {
    if (search.closure) constraints_.push_back({search.submap, search.node, search.closure->T_submap_node, true});
  }
  constraint_builder_.trimMatchers();  // none of this batch's matchers is used any more
}

void PoseGraph::optimize(int max_num_iterations) {
  nodes_since_optimization_ = 0;
  if (nodes_.empty()) return;
  const auto start = std::chrono::steady_clock::now();
  last_summary_ = solve(max_num_iterations);
  // The robust loss only weakens a wrong closure: the poses still lean towards it. Solved
  // once more without the dropped ones (the second solve's residuals are not checked again).
  if (last_summary_.usable && dropLoopClosures() > 0) last_summary_ = solve(max_num_iterations);
  if (last_summary_.usable) trimOverlappingSubmaps();  // on the poses just optimised
  ++num_optimizations_;
  last_optimization_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

SpaSummary PoseGraph::solve(int max_num_iterations) {
  // Trimmed submaps and nodes are left out: `index` maps submaps, then nodes, to the
  // parameters (-1: trimmed); without trimming it is the identity.
  const int num_submaps = static_cast<int>(submaps_.size());
  std::vector<int> index(submaps_.size() + nodes_.size(), -1);
  std::vector<Pose2> poses;
  poses.reserve(submaps_.size() + nodes_.size());
  for (int s = 0; s < num_submaps; ++s) {
    if (submaps_[s].trimmed) continue;
    index[s] = static_cast<int>(poses.size());
    poses.push_back(submaps_[s].T_global_submap);
  }
  for (size_t n = 0; n < nodes_.size(); ++n) {
    if (nodes_[n].trimmed) continue;
    index[num_submaps + n] = static_cast<int>(poses.size());
    poses.push_back(nodes_[n].T_global_node);
  }
  const auto node_index = [&](size_t n) { return index[num_submaps + n]; };
  const Eigen::Matrix3d intra = weightsToSqrtInformation(options_.matcher_translation_weight, options_.matcher_rotation_weight);
  const Eigen::Matrix3d inter = weightsToSqrtInformation(options_.constraint_builder.loop_closure_translation_weight,
                                                         options_.constraint_builder.loop_closure_rotation_weight);
  std::vector<SpaConstraint> constraints;
  constraints.reserve(constraints_.size() + nodes_.size());
  for (const auto& c : constraints_) {
    constraints.push_back({index[c.submap], node_index(c.node), c.T_submap_node, c.loop_closure ? inter : intra, c.loop_closure});
  }
  // Consecutive nodes keep their local-SLAM relative pose and, where their scans matched,
  // also the scans' relative pose (by default its rotation only). A node whose node before
  // was trimmed has none (as in Cartographer: local SLAM's drift over the gap is no constraint).
  const Eigen::Matrix3d local = weightsToSqrtInformation(options_.local_slam_pose_translation_weight,
                                                         options_.local_slam_pose_rotation_weight);
  const Eigen::Matrix3d scan_to_scan = weightsToSqrtInformation(options_.scan_to_scan_translation_weight,
                                                                options_.scan_to_scan_rotation_weight);
  for (size_t n = 1; n < nodes_.size(); ++n) {
    if (nodes_[n - 1].trimmed || nodes_[n].trimmed) continue;
    constraints.push_back({node_index(n - 1), node_index(n), nodes_[n - 1].T_local_node.between(nodes_[n].T_local_node),
                           local, false});
    if (nodes_[n].T_previous_node) {
      constraints.push_back({node_index(n - 1), node_index(n), *nodes_[n].T_previous_node, scan_to_scan, false});
    }
  }
  SpaOptions spa = options_.optimization;
  spa.max_num_iterations = max_num_iterations;
  // The first submap left stays where it is (0 until it is trimmed).
  const SpaSummary summary = solveSpa(spa, constraints, {0}, &poses);
  if (summary.usable) {
    for (int s = 0; s < num_submaps; ++s) {
      if (index[s] >= 0) submaps_[s].T_global_submap = poses[static_cast<size_t>(index[s])];
    }
    for (size_t n = 0; n < nodes_.size(); ++n) {
      if (node_index(n) >= 0) nodes_[n].T_global_node = poses[static_cast<size_t>(node_index(n))];
    }
    const SubmapState& newest = submaps_.back();
    T_global_local_ = newest.T_global_submap * newest.submap->T_local_submap().inverse();
  }
  return summary;
}

int PoseGraph::dropLoopClosures() {
  const double max_residual_m = options_.max_loop_closure_residual_m;
  if (max_residual_m <= 0.0) return 0;
  const auto wrong = [&](const Constraint& c) {
    if (!c.loop_closure) return false;
    const Pose2 optimized = submaps_[static_cast<size_t>(c.submap)].T_global_submap.between(
        nodes_[static_cast<size_t>(c.node)].T_global_node);
    return c.T_submap_node.between(optimized).translation().norm() > max_residual_m;
  };
  const size_t before = constraints_.size();
  constraints_.erase(std::remove_if(constraints_.begin(), constraints_.end(), wrong), constraints_.end());
  const int dropped = static_cast<int>(before - constraints_.size());
  num_loop_closures_dropped_ += dropped;
  return dropped;
}

void PoseGraph::trimOverlappingSubmaps() {
  const OverlappingSubmapsTrimmerOptions& options = options_.overlapping_submaps_trimmer;
  if (!options.enabled) return;
  const int num_finished = static_cast<int>(
      std::count_if(submaps_.begin(), submaps_.end(), [](const SubmapState& s) { return s.finished; }));
  if (num_finished - trimmer_finished_submaps_ < options.min_added_submaps_count) return;
  trimmer_finished_submaps_ = num_finished;
  std::vector<PlacedSubmap> placed;
  for (const SubmapState& s : submaps_) {
    if (s.finished && !s.trimmed) placed.push_back({s.submap.get(), s.T_global_submap});
  }
  if (placed.empty()) return;
  trimSubmaps(findSubmapsToTrim(placed, options, placed.front().submap->grid().resolution()));
}

void PoseGraph::trimSubmaps(const std::vector<int>& ids) {
  if (ids.empty()) return;
  for (int id : ids) {
    SubmapState& s = submaps_[static_cast<size_t>(id)];
    s.trimmed = true;
    s.submap = trimmedStub(*s.submap);  // the grid is freed once no snapshot holds it
    constraint_builder_.forget(id);
    trimmed_submaps_.push_back(id);
  }
  markTrimmedNodes();
  const auto gone = [&](const Constraint& c) {
    return submaps_[static_cast<size_t>(c.submap)].trimmed || nodes_[static_cast<size_t>(c.node)].trimmed;
  };
  constraints_.erase(std::remove_if(constraints_.begin(), constraints_.end(), gone), constraints_.end());
}

void PoseGraph::markTrimmedNodes() {
  for (NodeState& node : nodes_) {
    if (node.trimmed || !std::all_of(node.submaps.begin(), node.submaps.end(),
                                     [&](int s) { return submaps_[static_cast<size_t>(s)].trimmed; })) {
      continue;
    }
    node.trimmed = true;
    PointCloud().swap(node.points);
    ++num_nodes_trimmed_;
  }
}

void PoseGraph::publish() {
  auto snapshot = std::make_shared<PoseGraphSnapshot>();
  snapshot->T_global_node.reserve(nodes_.size());
  for (const auto& node : nodes_) snapshot->T_global_node.push_back(node.T_global_node);
  for (const auto& submap : submaps_) {
    snapshot->T_global_submap.push_back(submap.T_global_submap);
    snapshot->submaps.push_back(submap.submap);
  }
  snapshot->T_global_local = T_global_local_;
  snapshot->num_nodes = static_cast<int>(nodes_.size());
  snapshot->num_constraints = static_cast<int>(constraints_.size());
  for (const auto& c : constraints_) snapshot->num_loop_closures += c.loop_closure ? 1 : 0;
  snapshot->num_loop_closures_dropped = num_loop_closures_dropped_;
  snapshot->num_loop_closure_searches = constraint_builder_.numSearches();
  snapshot->num_loop_closure_grids_built = constraint_builder_.numMatchersBuilt();
  snapshot->loop_closure_grids_mb = static_cast<double>(constraint_builder_.matcherBytes()) / 1e6;
  snapshot->num_optimizations = num_optimizations_;
  snapshot->last_optimization_s = last_optimization_s_;
  snapshot->last_summary = last_summary_;
  snapshot->trimmed_submaps = trimmed_submaps_;
  snapshot->num_nodes_trimmed = num_nodes_trimmed_;
  std::lock_guard<std::mutex> lock(snapshot_mutex_);
  snapshot_ = std::move(snapshot);
  if (lagged()) history_.emplace_back(num_worker_nodes_, snapshot_);
}

namespace {

// Unfinished submaps keep changing while mapping goes on: the state gets its own copy.
std::shared_ptr<const Submap> stableCopy(const std::shared_ptr<const Submap>& submap) {
  return submap->finished() ? submap : std::make_shared<const Submap>(*submap);
}

}  // namespace

PoseGraph::PoseGraph(const PoseGraphOptions& options, const PoseGraphState& state,
                     const std::vector<std::shared_ptr<Submap>>& active_submaps)
    : PoseGraph(options) {
  std::lock_guard<std::mutex> lock(queue_mutex_);  // the worker reads its state only after taking this lock
  for (const NodeData& n : state.nodes) {
    nodes_.push_back({n.utime, n.T_local_node, n.T_global_node, n.points_node, n.submaps, n.T_previous_node, false});
  }
  for (const SubmapData& s : state.submaps) submaps_.push_back({s.submap, s.T_global_submap, s.submap->finished(), false});
  for (const auto& submap : active_submaps) submaps_[static_cast<size_t>(submap->id())].submap = submap;
  for (const ConstraintData& c : state.constraints) {
    constraints_.push_back({c.submap, c.node, c.T_submap_node, c.loop_closure});
  }
  constraint_builder_.restoreCounters(state.samplers, state.num_loop_closure_searches);
  for (int id : state.trimmed_submaps) {
    submaps_[static_cast<size_t>(id)].trimmed = true;
    trimmed_submaps_.push_back(id);
  }
  if (!trimmed_submaps_.empty()) markTrimmedNodes();
  trimmer_finished_submaps_ = state.trimmer_finished_submaps;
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
  state.trimmed_submaps = trimmed_submaps_;
  state.trimmer_finished_submaps = trimmer_finished_submaps_;
  state.T_global_local = T_global_local_;
  state.nodes_since_optimization = nodes_since_optimization_;
  state.num_optimizations = num_optimizations_;
  state.num_loop_closure_searches = constraint_builder_.numSearches();
  state.num_loop_closures_dropped = num_loop_closures_dropped_;
  state.last_optimization_s = last_optimization_s_;
  return state;
}

}  // namespace cairn::mapping
