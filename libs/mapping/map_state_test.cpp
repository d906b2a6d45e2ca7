#include "mapping/map_state.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <random>

#include "core/angles.h"
#include "mapping/testing_world.h"
#include "testing/catch.h"

namespace cairn::mapping {
namespace {

// Odometry and scans around the loop world (2% odometry scale error, 1 cm range noise),
// fed from step `begin` to `end`.
struct Drive : testing::LoopDrive {
  // With `odometry_gap`, no odometry for steps 20 to 29: the scans more than 0.5 s after the
  // last sample are predicted without odometry (and counted).
  void feed(GraphSlam* slam, size_t begin, size_t end, bool odometry_gap = false) const {
    for (size_t k = begin; k < end; ++k) {
      if (!odometry_gap || k < 20 || k >= 30) slam->addOdometry(stamp(k), odometry[k]);
      slam->addScan(stamp(k), scans[k]);
    }
  }
};

const Drive& drive() {
  static const Drive d;
  return d;
}

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("cairn_map_state_" + std::to_string(::getpid()) + "_" + name)).string();
}

void requireSameGrid(const OccupancyGrid& a, const OccupancyGrid& b) {
  REQUIRE(a.width > 0);
  CHECK(a.width == b.width);
  CHECK(a.height == b.height);
  CHECK(a.resolution_m == b.resolution_m);
  CHECK(a.origin_x_m == b.origin_x_m);
  CHECK(a.origin_y_m == b.origin_y_m);
  CHECK(a.cells == b.cells);
}

void requireSameTrajectory(const Mapper& a, const Mapper& b) {
  const auto ta = a.trajectory();
  const auto tb = b.trajectory();
  REQUIRE(ta.size() == tb.size());
  for (size_t n = 0; n < ta.size(); ++n) {
    CHECK(ta[n].utime == tb[n].utime);
    CHECK(ta[n].T_map_base.vector() == tb[n].T_map_base.vector());
  }
}

// The whole loop mapped inline, with the odometry gap, and finished: shared by the tests
// that need a whole run.
GraphSlam& wholeRun() {
  static GraphSlam* slam = [] {
    auto* s = new GraphSlam(testing::loopWorldSlamOptions(false));
    drive().feed(s, 0, drive().truth.size(), true);
    s->finish();
    return s;
  }();
  return *slam;
}

// A small state (about a quarter of the loop) for the corruption tests.
const std::string& smallStateBytes() {
  static const std::string bytes = [] {
    GraphSlam slam(testing::loopWorldSlamOptions(false));
    drive().feed(&slam, 0, drive().truth.size() / 4);
    return encodeMapState(slam.captureState());
  }();
  return bytes;
}

}  // namespace

TEST_CASE("a saved graph SLAM state loads back to the identical map and poses") {
  GraphSlam slam(testing::loopWorldSlamOptions(true));  // the back end in its thread: capture waits for it
  const Drive& d = drive();
  d.feed(&slam, 0, d.truth.size());
  slam.finish();
  const std::string path = tempPath("full.state");
  saveMapState(path, slam.captureState());
  REQUIRE(isMapStateFile(path));
  const MapState loaded = loadMapState(path);
  std::filesystem::remove(path);

  CHECK(options::toYaml(loaded.options) == options::toYaml(testing::loopWorldSlamOptions(true)));
  requireSameGrid(renderMapState(loaded), slam.occupancyGrid());
  GraphSlam restored(loaded, loaded.options);
  requireSameGrid(restored.occupancyGrid(), slam.occupancyGrid());
  requireSameTrajectory(restored, slam);
  for (size_t k = 0; k < d.truth.size(); k += 7) {
    CHECK(restored.poseAt(Drive::stamp(k))->vector() == slam.poseAt(Drive::stamp(k))->vector());
  }
  const MapperStatus a = restored.status();
  const MapperStatus b = slam.status();
  CHECK(a.num_scans == b.num_scans);
  CHECK(a.num_nodes == b.num_nodes);
  CHECK(a.num_submaps == b.num_submaps);
  CHECK(a.num_constraints == b.num_constraints);
  CHECK(a.num_loop_closures == b.num_loop_closures);
  CHECK(a.num_optimizations == b.num_optimizations);
  CHECK(a.num_scans_without_odometry == b.num_scans_without_odometry);
}

TEST_CASE("mapping continued from a saved state matches mapping without the break") {
  const Drive& d = drive();
  const size_t half = d.truth.size() / 2;
  GraphSlam& whole = wholeRun();
  REQUIRE(half > 30);

  GraphSlam first(testing::loopWorldSlamOptions(false));
  d.feed(&first, 0, half, true);
  const MapState saved = decodeMapState(encodeMapState(first.captureState()), "<memory>");
  const int saved_nodes = static_cast<int>(saved.pose_graph.nodes.size());
  const int saved_submaps = static_cast<int>(saved.pose_graph.submaps.size());
  GraphSlam continued(saved, saved.options);
  d.feed(&continued, half, d.truth.size());
  continued.finish();

  requireSameTrajectory(continued, whole);
  requireSameGrid(continued.occupancyGrid(), whole.occupancyGrid());
  CHECK(continued.status().num_scans == static_cast<int>(d.truth.size()));
  // The scans of the first half predicted without odometry are still counted.
  CHECK(first.status().num_scans_without_odometry > 0);
  CHECK(saved.num_scans_without_odometry == first.status().num_scans_without_odometry);
  CHECK(continued.status().num_scans_without_odometry == whole.status().num_scans_without_odometry);
  CHECK(saved.pose_graph.num_loop_closures_dropped == first.status().num_loop_closures_dropped);
  CHECK(continued.status().num_loop_closures_dropped == whole.status().num_loop_closures_dropped);
  CHECK(continued.status().num_loop_closures == whole.status().num_loop_closures);
  // Node ids went on from the saved ones, and new nodes closed loops with saved submaps.
  const MapState end = continued.captureState();
  REQUIRE(static_cast<int>(end.pose_graph.nodes.size()) > saved_nodes);
  CHECK(end.pose_graph.nodes[static_cast<size_t>(saved_nodes)].utime > saved.pose_graph.nodes.back().utime);
  int closures_to_saved_submaps = 0;
  for (const ConstraintData& c : end.pose_graph.constraints) {
    closures_to_saved_submaps += c.loop_closure && c.node >= saved_nodes && c.submap < saved_submaps - 2 ? 1 : 0;
  }
  CHECK(closures_to_saved_submaps > 0);
}

TEST_CASE("constraint records hold every constraint, and the closures agree with the truth through the submap's first node") {
  const Drive& d = drive();
  GraphSlam& slam = wholeRun();
  const MapState state = slam.captureState();
  const std::vector<ConstraintRecord> records = constraintRecords(state);
  REQUIRE(records.size() == state.pose_graph.constraints.size());
  std::map<int, const ConstraintRecord*> anchor;  // each submap's first node, from local SLAM's constraints
  int num_loop_closures = 0;
  for (const ConstraintRecord& r : records) {
    CHECK(r.node_utime == state.pose_graph.nodes[static_cast<size_t>(r.node)].utime);
    CHECK(r.score >= 0.1);
    CHECK(r.score <= 0.9);
    if (!r.loop_closure && (anchor.count(r.submap) == 0 || r.node < anchor[r.submap]->node)) anchor[r.submap] = &r;
    num_loop_closures += r.loop_closure ? 1 : 0;
  }
  REQUIRE(num_loop_closures == slam.status().num_loop_closures);
  REQUIRE(num_loop_closures > 0);
  const auto truthAt = [&](Utime utime) { return d.truth[static_cast<size_t>((utime - Drive::stamp(0)) / 100'000)]; };
  for (const ConstraintRecord& r : records) {
    if (!r.loop_closure) continue;
    const ConstraintRecord& a = *anchor.at(r.submap);
    const Pose2 measured = a.T_submap_node.between(r.T_submap_node);
    const Pose2 error = measured.between(truthAt(a.node_utime).between(truthAt(r.node_utime)));
    CHECK(error.translation().norm() < 0.2);
    CHECK(std::abs(error.yaw()) < degToRad(2.0));
    // The optimised graph agrees with the closure (no wrong closure in this world).
    CHECK(r.T_submap_node.between(r.T_submap_node_optimized).translation().norm() < 0.2);
  }
}

TEST_CASE("a truncated map state is refused with the file name and the reason") {
  const std::string& bytes = smallStateBytes();
  REQUIRE(bytes.size() > 1000);
  std::vector<size_t> cuts;
  for (size_t n = 0; n < 300; ++n) cuts.push_back(n);
  for (size_t k = 1; k < 400; ++k) cuts.push_back(bytes.size() * k / 400);
  cuts.push_back(bytes.size() - 1);
  for (size_t cut : cuts) {
    CAPTURE(cut);
    try {
      decodeMapState(bytes.substr(0, cut), "cut.state");
      FAIL("a truncated state loaded");
    } catch (const MapStateError& e) {
      CHECK(std::string(e.what()).rfind("cut.state: ", 0) == 0);
    }
  }
  CHECK_THROWS_WITH(decodeMapState(bytes + "x", "long.state"), Catch::Contains("bytes after the end"));
}

TEST_CASE("saving over a state is atomic: a reader of the old file still loads it whole") {
  const MapState small = decodeMapState(smallStateBytes(), "small.state");
  const std::string path = tempPath("overwrite.state");
  saveMapState(path, small);
  std::ifstream reader(path, std::ios::binary);  // e.g. a localizer loading the map right now
  REQUIRE(reader);
  saveMapState(path, MapState{});  // a state saved in place would truncate the reader's file
  const std::string read((std::istreambuf_iterator<char>(reader)), std::istreambuf_iterator<char>());
  CHECK(read == smallStateBytes());
  CHECK(loadMapState(path).pose_graph.nodes.empty());
  CHECK_FALSE(std::filesystem::exists(path + ".tmp"));
  std::filesystem::remove(path);
  CHECK_THROWS_WITH(saveMapState(path + "/no/such/folder.state", small), Catch::Contains("cannot open for writing"));
}

TEST_CASE("a map state that is a device is refused, not read forever") {
  CHECK_THROWS_WITH(loadMapState("/dev/zero"), "/dev/zero: not a regular file");
  CHECK_FALSE(isMapStateFile("/dev/zero"));
}

TEST_CASE("a map state with flipped bytes is refused or loads consistently, never crashes") {
  const std::string& bytes = smallStateBytes();
  std::mt19937 rng(5);
  std::uniform_int_distribution<size_t> position(0, bytes.size() - 1);
  std::uniform_int_distribution<int> bit(0, 7);
  int refused = 0;
  const int trials = 600;
  for (int trial = 0; trial < trials; ++trial) {
    std::string corrupt = bytes;
    // Mostly the structure (the first bytes and the small records), sometimes anywhere.
    const size_t at = trial % 3 == 0 ? position(rng) : position(rng) % std::min<size_t>(bytes.size(), 4000);
    corrupt[at] = static_cast<char>(corrupt[at] ^ (1 << bit(rng)));
    CAPTURE(trial, at);
    try {
      const MapState state = decodeMapState(corrupt, "flipped.state");
      // What passed the checks must be usable.
      renderMapState(state);
      GraphSlam restored(state, state.options);
      restored.trajectory();
      if (trial % 50 == 0) drive().feed(&restored, drive().truth.size() / 4, drive().truth.size() / 4 + 2);
    } catch (const MapStateError& e) {
      ++refused;
      CHECK(std::string(e.what()).rfind("flipped.state: ", 0) == 0);
    }
  }
  CHECK(refused > trials / 4);
}

TEST_CASE("a map state of another format version or no magic is refused") {
  std::string bytes = smallStateBytes();
  const size_t version_at = 1 + 1 + 15;  // fixarray, fixstr header, "CAIRN_MAP_STATE"
  REQUIRE(bytes[version_at] == static_cast<char>(kMapStateVersion));
  bytes[version_at] = 7;
  CHECK_THROWS_WITH(decodeMapState(bytes, "v7.state"), Catch::Contains("v7.state: format version 7, this build reads version 5"));
  // Version 4 (before the trimmer's trimmed_submaps) is refused too, saying what to do.
  bytes[version_at] = 4;
  CHECK_THROWS_WITH(decodeMapState(bytes, "v4.state"),
                    Catch::Contains("v4.state: format version 4, this build reads version 5 (map the log again"));
  CHECK_THROWS_WITH(decodeMapState(std::string("\x93\xa3" "abc\x01\x80", 7), "x.state"), Catch::Contains("no CAIRN_MAP_STATE magic"));
  const std::string yaml = tempPath("map.yaml");
  std::ofstream(yaml) << "image: map.pgm\n";
  CHECK_FALSE(isMapStateFile(yaml));
  CHECK_FALSE(isMapStateFile(tempPath("absent")));
  CHECK_THROWS_WITH(loadMapState(yaml), Catch::Contains("map.yaml: "));
  CHECK_THROWS_WITH(loadMapState(tempPath("absent")), Catch::Contains("cannot open"));
  std::filesystem::remove(yaml);
}

TEST_CASE("a map state with indices out of range is refused naming the record") {
  MapState state = decodeMapState(smallStateBytes(), "small.state");
  REQUIRE(state.pose_graph.constraints.size() > 1);
  MapState bad = state;
  bad.pose_graph.constraints[1].node = static_cast<int>(bad.pose_graph.nodes.size());
  CHECK_THROWS_WITH(decodeMapState(encodeMapState(bad), "bad.state"), Catch::Contains("constraints[1].node: value"));
  bad = state;
  bad.pose_graph.nodes[0].T_global_node = Pose2::fromWrapped(std::nan(""), 0.0, 0.0);
  CHECK_THROWS_WITH(decodeMapState(encodeMapState(bad), "bad.state"), Catch::Contains("nodes[0].T_global_node.x: not a finite"));
  bad = state;
  bad.local_slam.active_submaps = {0};
  CHECK_THROWS_WITH(decodeMapState(encodeMapState(bad), "bad.state"), Catch::Contains("active_submaps: not the newest"));
  bad = state;
  std::swap(bad.scans[0], bad.scans[1]);
  CHECK_THROWS_WITH(decodeMapState(encodeMapState(bad), "bad.state"), Catch::Contains("scans[1]: stamp not after"));
}

}  // namespace cairn::mapping
