#include "sim/world.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

#include "core/angles.h"
#include "testing/catch.h"

namespace cairn::sim {
namespace {

std::vector<Segment> box(double w, double h) {
  return {{{0, 0}, {w, 0}}, {{w, 0}, {w, h}}, {{w, h}, {0, h}}, {{0, h}, {0, 0}}};
}

std::string tempDir() {
  const auto dir = std::filesystem::temp_directory_path() / ("cairn_world_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace

TEST_CASE("rays hit the walls of a box at the right distance") {
  SegmentWorld world(box(10, 4));
  CHECK(*world.raycast({2, 2}, {1, 0}, 20) == Approx(8));
  CHECK(*world.raycast({2, 2}, {-1, 0}, 20) == Approx(2));
  CHECK(*world.raycast({2, 2}, {0, 1}, 20) == Approx(2));
  const Eigen::Vector2d diagonal = Eigen::Vector2d(1, 1).normalized();
  CHECK(*world.raycast({2, 2}, diagonal, 20) == Approx(2 * std::sqrt(2.0)));
  CHECK_FALSE(world.raycast({2, 2}, {1, 0}, 5).has_value());
}

TEST_CASE("grid-accelerated ray casting agrees with brute force") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> coordinate(-20, 20);
  std::vector<Segment> segments;
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector2d a(coordinate(rng), coordinate(rng));
    const Eigen::Vector2d b = a + Eigen::Vector2d(coordinate(rng), coordinate(rng)) * 0.1;
    segments.push_back({a, b});
  }
  SegmentWorld world(segments, 0.7);
  SegmentWorld brute(segments, 1000.0);  // one cell: every segment tested
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector2d origin(coordinate(rng), coordinate(rng));
    const double a = angle(rng);
    const Eigen::Vector2d d(std::cos(a), std::sin(a));
    const auto fast = world.raycast(origin, d, 30);
    const auto slow = brute.raycast(origin, d, 30);
    REQUIRE(fast.has_value() == slow.has_value());
    if (fast) CHECK(*fast == Approx(*slow).margin(1e-9));
  }
}

TEST_CASE("free space keeps a margin from the walls") {
  SegmentWorld world(box(10, 4));
  CHECK(world.isFree({5, 2}, 0.5));
  CHECK_FALSE(world.isFree({5, 0.3}, 0.5));
}

TEST_CASE("a glass pane stops sound and the robot but not the lidar's light") {
  const std::string dir = tempDir();
  std::ofstream(dir + "/glass.world") << "0 0 10 0\n5 -1 5 1 glass  # a pane across\n";
  const auto segments = loadSegmentFile(dir + "/glass.world");
  REQUIRE(segments.size() == 2);
  CHECK_FALSE(segments[0].glass);
  CHECK(segments[1].glass);
  SegmentWorld world(segments);
  CHECK_FALSE(world.raycast({2, 0.5}, {1, 0}, 20).has_value());
  CHECK(*world.raycast({2, 0.5}, {1, 0}, 20, Ray::kSound) == Approx(3));
  CHECK_FALSE(world.isFree({5, 0.5}, 0.2));
  std::ofstream(dir + "/bad.world") << "0 0 1 1 wood\n";
  CHECK_THROWS_WITH(loadSegmentFile(dir + "/bad.world"), Catch::Contains("bad.world:1: expected"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("a PGM+YAML map becomes a world in map_server layout") {
  const std::string dir = tempDir();
  // 4x3 pixels, 1 m cells, origin (-1, -1); the top-right pixel is a wall.
  std::ofstream(dir + "/m.pgm") << "P2\n# test\n4 3\n255\n254 254 254 0\n254 254 254 254\n254 254 254 254\n";
  std::ofstream(dir + "/m.yaml") << "image: m.pgm\nresolution: 1.0\norigin: [-1.0, -1.0, 0.0]\n"
                                 << "occupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: 0\n";
  const auto world = loadOccupancyMap(dir + "/m.yaml");
  // The wall cell spans x in [2, 3], y in [1, 2].
  CHECK(*world->raycast({0.5, 1.5}, {1, 0}, 10) == Approx(1.5));
  CHECK_FALSE(world->raycast({0.5, 0.5}, {1, 0}, 10).has_value());
  CHECK_FALSE(world->isFree({2.5, 1.5}, 0.1));
  std::filesystem::remove_all(dir);
}

TEST_CASE("bad world files are clear errors") {
  const std::string dir = tempDir();
  std::ofstream(dir + "/bad.world") << "# walls\n0 0 1 1\n0 0 one 1\n";
  CHECK_THROWS_WITH(loadSegmentFile(dir + "/bad.world"), Catch::Contains("bad.world:3: expected 'x1 y1 x2 y2'"));
  std::ofstream(dir + "/bad.yaml") << "image: missing.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n";
  CHECK_THROWS_WITH(loadOccupancyMap(dir + "/bad.yaml"), Catch::Contains("missing.pgm: cannot open map image"));
  std::ofstream(dir + "/trunc.pgm") << "P5\n10 10\n255\nabc";
  std::ofstream(dir + "/trunc.yaml") << "image: trunc.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n";
  CHECK_THROWS_WITH(loadOccupancyMap(dir + "/trunc.yaml"), Catch::Contains("truncated"));
  CHECK_THROWS_WITH(loadSegmentFile(dir + "/none.world"), Catch::Contains("cannot open"));
  std::filesystem::remove_all(dir);
}

}  // namespace cairn::sim
