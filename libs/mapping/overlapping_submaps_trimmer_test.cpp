#include "mapping/overlapping_submaps_trimmer.h"

#include <set>

#include "core/options.h"
#include "mapping/graph_slam.h"
#include "mapping/map_state.h"
#include "mapping/testing_world.h"
#include "testing/catch.h"

namespace cairn::mapping {
namespace {

// A finished submap of the room seen from `poses` (room frame = submap frame).
std::shared_ptr<const Submap> roomSubmap(int id, const std::vector<Pose2>& poses) {
  const testing::World room = testing::makeRoom();
  ProbabilityGrid grid = testing::mapFromPoses(room, poses, testing::LidarModel{});
  grid.cropToKnown();
  return std::make_shared<const Submap>(id, Pose2(), std::move(grid), 2, true);
}

OverlappingSubmapsTrimmerOptions enabled(int fresh = 1, double min_area_m2 = 2.0) {
  OverlappingSubmapsTrimmerOptions options;
  options.enabled = true;
  options.fresh_submaps_count = fresh;
  options.min_covered_area_m2 = min_area_m2;
  options.min_added_submaps_count = 1;
  return options;
}

// Drives the loop world forward, back, forward, ... (`passes` times): every pass maps the
// same corridors again. The odometry of a backward pass retraces the forward one.
struct Passes {
  std::unique_ptr<GraphSlam> slam;
  std::vector<Pose2> truth;
  std::vector<Utime> stamps;
};

void drivePasses(GraphSlam& slam, const testing::LoopDrive& loop, int first_pass, int passes, Passes* out) {
  const size_t n = loop.truth.size();
  for (int pass = first_pass; pass < first_pass + passes; ++pass) {
    for (size_t j = 0; j < n; ++j) {
      const size_t k = pass % 2 == 0 ? j : n - 1 - j;
      const Utime utime = testing::LoopDrive::stamp(static_cast<size_t>(pass) * n + j);
      slam.addOdometry(utime, loop.odometry[k]);
      slam.addScan(utime, loop.scans[k]);
      out->truth.push_back(loop.truth[k]);
      out->stamps.push_back(utime);
    }
  }
}

GraphSlamOptions trimmingOptions(bool on) {
  GraphSlamOptions options = testing::loopWorldSlamOptions(false);
  options.pose_graph.deterministic_lag_nodes = 0;  // inline: the test sees each optimisation at once
  options.pose_graph.overlapping_submaps_trimmer = enabled();
  options.pose_graph.overlapping_submaps_trimmer.enabled = on;
  options.pose_graph.overlapping_submaps_trimmer.min_added_submaps_count = 3;
  return options;
}

double maxError(const Passes& run) {
  double worst = 0.0;
  for (size_t k = 0; k < run.truth.size(); ++k) {
    const Pose2 estimate = *run.slam->poseAt(run.stamps[k]);
    worst = std::max(worst, ((run.truth[0] * estimate).translation() - run.truth[k].translation()).norm());
  }
  return worst;
}

// Every constraint joins a live submap and a live node; trimmed submaps are stubs.
void checkConsistent(const MapState& state) {
  const std::set<int> trimmed(state.pose_graph.trimmed_submaps.begin(), state.pose_graph.trimmed_submaps.end());
  for (const ConstraintData& c : state.pose_graph.constraints) {
    CHECK(trimmed.count(c.submap) == 0);
    const auto& own = state.pose_graph.nodes[static_cast<size_t>(c.node)].submaps;
    CHECK(std::any_of(own.begin(), own.end(), [&](int s) { return trimmed.count(s) == 0; }));
  }
  for (int id : trimmed) {
    CHECK(state.pose_graph.submaps[static_cast<size_t>(id)].submap->grid().cells().size() == 1);
  }
  for (const NodeData& node : state.pose_graph.nodes) {
    const bool all_trimmed =
        std::all_of(node.submaps.begin(), node.submaps.end(), [&](int s) { return trimmed.count(s) > 0; });
    if (all_trimmed) CHECK(node.points_node.empty());
  }
}

// Three passes with the trimmer off and on, driven once for all the tests below.
struct ThreePasses {
  testing::LoopDrive loop{0.3, true};
  Passes off, on;
  ThreePasses() {
    off.slam = std::make_unique<GraphSlam>(trimmingOptions(false));
    on.slam = std::make_unique<GraphSlam>(trimmingOptions(true));
    drivePasses(*off.slam, loop, 0, 3, &off);
    drivePasses(*on.slam, loop, 0, 3, &on);
  }
};

ThreePasses& threePasses() {
  static ThreePasses run;
  return run;
}

}  // namespace

TEST_CASE("the trimmer removes a submap newer submaps cover and keeps the newest") {
  const std::vector<Pose2> poses{{3.0, 3.0, 0.0}, {7.0, 4.0, 1.0}};
  const auto old_submap = roomSubmap(0, poses);
  const auto new_submap = roomSubmap(1, poses);
  const std::vector<PlacedSubmap> placed{{old_submap.get(), Pose2()}, {new_submap.get(), Pose2()}};
  CHECK(findSubmapsToTrim(placed, enabled(), 0.05) == std::vector<int>{0});
  // Two fresh submaps per cell: both count.
  CHECK(findSubmapsToTrim(placed, enabled(2), 0.05).empty());
  // The order given does not matter: newer is the larger id.
  CHECK(findSubmapsToTrim({placed[1], placed[0]}, enabled(), 0.05) == std::vector<int>{0});
}

TEST_CASE("the trimmer keeps an older submap that still has uncovered area") {
  // The old submap saw the room from two places, the new one from one corner only: part
  // of the room (behind the inner wall and the boxes) is known only to the old one.
  const auto old_submap = roomSubmap(0, {{2.0, 2.0, 0.0}, {8.0, 6.0, 2.0}});
  const auto new_submap = roomSubmap(1, {{2.0, 2.0, 0.0}});
  const std::vector<PlacedSubmap> placed{{old_submap.get(), Pose2()}, {new_submap.get(), Pose2()}};
  CHECK(findSubmapsToTrim(placed, enabled(), 0.05).empty());
  // With an area threshold above what only the old one knows, it goes.
  CHECK(findSubmapsToTrim(placed, enabled(1, 1e5), 0.05) == std::vector<int>{0, 1});
  // The new one moved far away: the old one is the freshest at its cells again.
  const std::vector<PlacedSubmap> apart{{old_submap.get(), Pose2()}, {new_submap.get(), Pose2(100.0, 0.0, 0.0)}};
  CHECK(findSubmapsToTrim(apart, enabled(), 0.05).empty());
}

TEST_CASE("a trimmed submap's stub keeps its id, frame and scan count and knows no cell") {
  const auto submap = roomSubmap(4, {{3.0, 3.0, 0.0}});
  const auto stub = trimmedStub(*submap);
  CHECK(stub->id() == 4);
  CHECK(stub->finished());
  CHECK(stub->numRangeData() == submap->numRangeData());
  CHECK(stub->grid().cells().size() == 1);
  Eigen::Array2i lo, hi;
  CHECK_FALSE(stub->grid().knownBounds(&lo, &hi));
}

TEST_CASE("trimmer options are strict and validated") {
  auto yaml = YAML::Load(options::toYaml(GraphSlamOptions{}));
  CHECK_FALSE(yaml["pose_graph"]["overlapping_submaps_trimmer"]["enabled"].as<bool>());  // off unless configured
  auto with = [&](const char* key, const YAML::Node& value) {
    YAML::Node copy = YAML::Clone(yaml);
    copy["pose_graph"]["overlapping_submaps_trimmer"][key] = value;
    YAML::Emitter out;
    out << copy;
    return std::string(out.c_str());
  };
  CHECK_THROWS_WITH(options::loadString<GraphSlamOptions>(with("fresh_submaps_count", YAML::Node(0)), "m.yaml"),
                    Catch::Contains("fresh_submaps_count"));
  CHECK_THROWS_WITH(options::loadString<GraphSlamOptions>(with("min_covered_area_m2", YAML::Node(-1.0)), "m.yaml"),
                    Catch::Contains("min_covered_area_m2"));
  CHECK_THROWS_WITH(options::loadString<GraphSlamOptions>(with("fresh_submap_count", YAML::Node(1)), "m.yaml"),
                    Catch::Contains("fresh_submap_count"));
  GraphSlamOptions built;
  built.pose_graph.overlapping_submaps_trimmer.min_added_submaps_count = 0;
  CHECK_THROWS_AS(GraphSlam(built), options::Error);
}

TEST_CASE("graph SLAM revisiting the same corridors trims old submaps and their nodes, and stays consistent") {
  const Passes& off = threePasses().off;
  const Passes& on = threePasses().on;
  const MapperStatus s_off = off.slam->status();
  const MapperStatus s_on = on.slam->status();
  CAPTURE(s_on.num_submaps, s_on.num_submaps_trimmed, s_on.num_nodes, s_on.num_nodes_trimmed, s_on.num_constraints,
          s_off.num_constraints, s_on.num_loop_closures);
  CHECK(s_off.num_submaps_trimmed == 0);
  CHECK(s_on.num_submaps == s_off.num_submaps);  // the same submaps were made
  // Three passes over one loop: what is left is about the newest pass.
  CHECK(s_on.num_submaps_trimmed >= s_on.num_submaps / 2);
  CHECK(s_on.num_nodes_trimmed > 0);
  CHECK(s_on.num_constraints < s_off.num_constraints / 2);
  CHECK(maxError(on) < 0.15);
  const MapState state = on.slam->captureState();
  checkConsistent(state);
  // The map still covers the loop: no fewer known cells than a tenth under the untrimmed one's.
  const OccupancyGrid map_on = on.slam->occupancyGrid();
  const OccupancyGrid map_off = off.slam->occupancyGrid();
  const auto known = [](const OccupancyGrid& g) { return std::count_if(g.cells.begin(), g.cells.end(), [](int8_t c) { return c >= 0; }); };
  CHECK(known(map_on) > 0.9 * static_cast<double>(known(map_off)));
}

TEST_CASE("a trimmed graph saves, loads and continues mapping") {
  const MapState saved = threePasses().on.slam->captureState();
  REQUIRE_FALSE(saved.pose_graph.trimmed_submaps.empty());
  const MapState loaded = decodeMapState(encodeMapState(saved), "trimmed.state");
  CHECK(loaded.pose_graph.trimmed_submaps == saved.pose_graph.trimmed_submaps);
  CHECK(loaded.pose_graph.trimmer_finished_submaps == saved.pose_graph.trimmer_finished_submaps);
  CHECK(encodeMapState(loaded) == encodeMapState(saved));
  Passes resumed;
  resumed.truth = threePasses().on.truth;
  resumed.stamps = threePasses().on.stamps;
  resumed.slam = std::make_unique<GraphSlam>(loaded, loaded.options);
  CHECK(resumed.slam->status().num_submaps_trimmed == static_cast<int>(saved.pose_graph.trimmed_submaps.size()));
  drivePasses(*resumed.slam, threePasses().loop, 3, 1, &resumed);
  resumed.slam->finish();
  const MapperStatus s = resumed.slam->status();
  CHECK(s.num_submaps_trimmed > static_cast<int>(saved.pose_graph.trimmed_submaps.size()));
  CHECK(maxError(resumed) < 0.15);
  checkConsistent(resumed.slam->captureState());
}

TEST_CASE("a state with a constraint on a trimmed submap is refused") {
  MapState state = threePasses().on.slam->captureState();
  REQUIRE_FALSE(state.pose_graph.trimmed_submaps.empty());
  state.pose_graph.constraints.push_back({state.pose_graph.trimmed_submaps.front(), 0, Pose2(), true});
  CHECK_THROWS_WITH(decodeMapState(encodeMapState(state), "bad.state"), Catch::Contains("trimmed"));
}

}  // namespace cairn::mapping
