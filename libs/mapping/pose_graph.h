#pragma once

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "core/time.h"
#include "mapping/constraint_builder.h"
#include "mapping/overlapping_submaps_trimmer.h"
#include "mapping/sparse_pose_adjustment.h"
#include "mapping/submap.h"

namespace cairn::mapping {

// Cartographer's 2D pose-graph defaults.
struct PoseGraphOptions {
  int optimize_every_n_nodes = 90;
  bool run_in_background = true;  // false: loop closure and optimisation run inside addNode
  // With run_in_background false and this above 0, the back end still runs in its own thread
  // but snapshot() shows its results exactly this many nodes late (waiting for them if the
  // thread is behind): as deterministic as inline, while local SLAM and loop closure overlap.
  int deterministic_lag_nodes = 90;
  double matcher_translation_weight = 5e2;
  double matcher_rotation_weight = 1.6e3;
  double local_slam_pose_translation_weight = 1e5;
  double local_slam_pose_rotation_weight = 1e5;
  // Not in Cartographer: the relative pose of consecutive nodes from matching their scans
  // (local_slam.scan_to_scan_matcher), as a second constraint between them. At half local
  // SLAM's rotation weight the rotation between them goes a third of the way from local
  // SLAM's to the scans'. Intel (m / deg) at 0.5e5 / 1e5 / 2e5: 0.0210 / 0.349, 0.0217 /
  // 0.361, 0.0252 / 0.456 (MIT CSAIL's rotation 0.356 / 0.340 / 0.345): half keeps away from
  // where Intel breaks. The translation stays local SLAM's: on Intel, the scans' full
  // relative pose put the long relations at 0.048 m against 0.026 m.
  double scan_to_scan_translation_weight = 0.0;
  double scan_to_scan_rotation_weight = 5e4;
  int max_num_final_iterations = 200;
  int loop_closure_threads = 2;  // searches of one node insertion run on this many threads
  // After each optimisation, loop closures whose optimised residual (the translation between
  // the closure's T_submap_node and the optimised T_global_submap^-1 T_global_node) exceeds
  // this are dropped for good and the graph is optimised once more without them: a wrong
  // closure the robust loss overruled keeps a residual of metres, right ones centimetres
  // (bench/mapping_sim). 0: keep every closure.
  double max_loop_closure_residual_m = 0.5;
  ConstraintBuilderOptions constraint_builder;
  SpaOptions optimization;
  // After an optimisation: finished submaps covered by newer ones leave the graph with their
  // constraints and the nodes in no other submap (overlapping_submaps_trimmer.h).
  OverlappingSubmapsTrimmerOptions overlapping_submaps_trimmer;
  template <class V> void visit(V& v) {
    v("optimize_every_n_nodes", optimize_every_n_nodes, options::AtLeast(0));
    v("run_in_background", run_in_background);
    v("deterministic_lag_nodes", deterministic_lag_nodes, options::AtLeast(0));
    v("matcher_translation_weight", matcher_translation_weight, options::AtLeast(0.0));
    v("matcher_rotation_weight", matcher_rotation_weight, options::AtLeast(0.0));
    v("local_slam_pose_translation_weight", local_slam_pose_translation_weight, options::AtLeast(0.0));
    v("local_slam_pose_rotation_weight", local_slam_pose_rotation_weight, options::AtLeast(0.0));
    v("scan_to_scan_translation_weight", scan_to_scan_translation_weight, options::AtLeast(0.0));
    v("scan_to_scan_rotation_weight", scan_to_scan_rotation_weight, options::AtLeast(0.0));
    v("max_num_final_iterations", max_num_final_iterations, options::AtLeast(1));
    v("loop_closure_threads", loop_closure_threads, options::Range(1, 64));
    v("max_loop_closure_residual_m", max_loop_closure_residual_m, options::AtLeast(0.0));
    v("constraint_builder", constraint_builder);
    v("optimization", optimization);
    v("overlapping_submaps_trimmer", overlapping_submaps_trimmer);
  }
};

// A scan node as local SLAM hands it over: its local pose, its points for loop closure and
// the submaps it went into (oldest first) with whether each was finished by it.
struct NodeInsertion {
  Utime utime = 0;
  Pose2 T_local_node;
  PointCloud points_node;
  // The node's pose relative to the node before, from matching their scans (empty: local
  // SLAM's relative pose stands).
  std::optional<Pose2> T_previous_node;
  std::vector<std::shared_ptr<const Submap>> submaps;
  std::vector<bool> finished;
};

struct PoseGraphState;  // map_state.h

// What the optimiser last produced; immutable once published.
struct PoseGraphSnapshot {
  std::vector<Pose2> T_global_node;  // by node index, as of the last optimisation
  std::vector<Pose2> T_global_submap;
  std::vector<std::shared_ptr<const Submap>> submaps;
  Pose2 T_global_local;  // the correction for nodes and poses newer than the snapshot
  int num_nodes = 0;
  int num_constraints = 0;
  int num_loop_closures = 0;
  int num_loop_closures_dropped = 0;  // by max_loop_closure_residual_m; not in num_constraints
  int num_loop_closure_searches = 0;
  int num_loop_closure_grids_built = 0;  // precomputed grid stacks built (again after being dropped)
  double loop_closure_grids_mb = 0.0;    // held now (at most ConstraintBuilder::kMaxMatcherBytes)
  int num_optimizations = 0;
  double last_optimization_s = 0.0;
  SpaSummary last_summary;
  // Submaps the trimmer took out (ids, in the order trimmed): `submaps` holds their stubs
  // (trimmedStub), `T_global_node` the trimmed nodes' last optimised poses.
  std::vector<int> trimmed_submaps;
  int num_nodes_trimmed = 0;
};

// The global SLAM back end: nodes and submaps joined by constraints (from local SLAM and
// from loop closure), optimised every N nodes by sparse pose adjustment. With
// run_in_background, all of that runs in one worker thread; addNode only queues, so local
// SLAM never waits. The worker touches only finished submaps, which no longer change.
class PoseGraph {
 public:
  explicit PoseGraph(const PoseGraphOptions& options);
  ~PoseGraph();
  PoseGraph(const PoseGraph&) = delete;
  PoseGraph& operator=(const PoseGraph&) = delete;

  void addNode(NodeInsertion insertion);
  // Waits for queued nodes, then optimises with max_num_final_iterations.
  void runFinalOptimization();
  std::shared_ptr<const PoseGraphSnapshot> snapshot() const;

  // Persistence (map_state.h): a graph restored from a saved state, and a
  // copy of the whole graph taken once queued nodes are processed. `active_submaps` (local
  // SLAM's, which it keeps filling) replace the state's submaps of the same id.
  PoseGraph(const PoseGraphOptions& options, const PoseGraphState& state,
            const std::vector<std::shared_ptr<Submap>>& active_submaps);
  PoseGraphState captureState();

 private:
  struct Work {
    NodeInsertion insertion;
    bool final_optimization = false;
  };
  struct NodeState {
    Utime utime;
    Pose2 T_local_node;
    Pose2 T_global_node;
    PointCloud points;
    std::vector<int> submaps;
    std::optional<Pose2> T_previous_node;
    bool trimmed = false;  // all its submaps were trimmed: out of the graph, its points freed
  };
  struct SubmapState {
    std::shared_ptr<const Submap> submap;  // a trimmed one's stub
    Pose2 T_global_submap;
    bool finished = false;
    bool trimmed = false;
  };
  struct Constraint {
    int submap;
    int node;
    Pose2 T_submap_node;
    bool loop_closure;
  };

  void workerLoop();
  void process(Work work);
  void addNodeToGraph(NodeInsertion insertion);
  void searchLoopClosures(const std::vector<std::pair<int, int>>& submap_node_pairs);
  // Appends `sampled` to `pairs`, or `budget` of them evenly spread and rotated by `shift`.
  static void spreadWithinBudget(const std::vector<std::pair<int, int>>& sampled, int budget, int shift,
                                 std::vector<std::pair<int, int>>* pairs);
  // Solves, drops the loop closures over max_loop_closure_residual_m and, if any, solves again.
  void optimize(int max_num_iterations);
  SpaSummary solve(int max_num_iterations);
  int dropLoopClosures();
  // The overlapping-submaps trimmer, once min_added_submaps_count submaps finished since it
  // last ran.
  void trimOverlappingSubmaps();
  void trimSubmaps(const std::vector<int>& ids);
  // Nodes all of whose submaps are trimmed leave the graph too (points freed, counted).
  void markTrimmedNodes();
  void publish();
  bool lagged() const { return !options_.run_in_background && options_.deterministic_lag_nodes > 0; }

  PoseGraphOptions options_;
  ConstraintBuilder constraint_builder_;
  // Worker-thread state.
  std::vector<NodeState> nodes_;
  std::vector<SubmapState> submaps_;
  std::vector<Constraint> constraints_;
  Pose2 T_global_local_;
  int nodes_since_optimization_ = 0;
  int num_optimizations_ = 0;
  // Each (submap, node) pair is searched at most once (when the node is added if the submap is
  // finished, else when the submap finishes), so a dropped closure is never found again.
  int num_loop_closures_dropped_ = 0;
  SpaSummary last_summary_;
  double last_optimization_s_ = 0.0;
  long num_worker_nodes_ = 0;  // nodes processed since construction (the worker's count)
  std::vector<int> trimmed_submaps_;  // in the order trimmed
  int num_nodes_trimmed_ = 0;
  int trimmer_finished_submaps_ = 0;  // finished submaps when the trimmer last ran
  // Hand-off between threads.
  mutable std::mutex queue_mutex_;
  mutable std::condition_variable queue_changed_;
  std::deque<Work> queue_;
  bool busy_ = false;
  bool stop_ = false;
  // Lagged mode: nodes queued (caller's thread), nodes the worker has processed, and what
  // it published after each number of processed nodes (oldest first; pruned by snapshot()).
  long num_added_ = 0;
  long synced_until_ = 0;  // runFinalOptimization waited for everything up to here
  long num_processed_ = 0;  // num_worker_nodes_ once each node is done, under queue_mutex_
  mutable std::mutex snapshot_mutex_;
  std::shared_ptr<const PoseGraphSnapshot> snapshot_;
  mutable std::deque<std::pair<long, std::shared_ptr<const PoseGraphSnapshot>>> history_;
  std::thread worker_;
};

}  // namespace cairn::mapping
