#include "sim/people.h"

#include <cmath>

#include "core/angles.h"
#include "core/options.h"
#include "sim/simulator.h"
#include "testing/catch.h"

namespace cairn::sim {
namespace {

Person walker(std::vector<std::vector<double>> path, double speed = 1.0, double start = 0.0) {
  Person p;
  p.path_xy_m = std::move(path);
  p.speed_mps = speed;
  p.start_s = start;
  return p;
}

struct Scans : SensorSink {
  std::vector<LaserScan> scans;
  void onScan(const LaserScan& s) override { scans.push_back(s); }
  void onTicks(const WheelTicks&) override {}
  void onOdometry(const WheelOdometrySample&) override {}
  void onImu(const ImuSample&) override {}
  void onGps(const GpsFix&) override {}
  void onGroundTruth(const GroundTruth&) override {}
  void onSonar(const SonarReading&) override {}
};

// The beam nearest straight ahead (angle 0) of a scan.
float rangeAhead(const LaserScan& scan) {
  size_t best = 0;
  for (size_t i = 1; i < scan.size(); ++i) {
    if (std::abs(scan.angles_rad[i]) < std::abs(scan.angles_rad[best])) best = i;
  }
  return scan.ranges_m[best];
}

}  // namespace

TEST_CASE("a person walks the path there and back at their pace, along every leg") {
  Crowd crowd({walker({{0, 0}, {4, 0}, {4, 2}}, 1.0)});
  crowd.setTime(2.0);
  CHECK(crowd.positions()[0].isApprox(Eigen::Vector2d(2, 0)));
  crowd.setTime(5.0);
  CHECK(crowd.positions()[0].isApprox(Eigen::Vector2d(4, 1)));
  crowd.setTime(6.0);  // the end of the path
  CHECK(crowd.positions()[0].isApprox(Eigen::Vector2d(4, 2)));
  crowd.setTime(9.0);  // on the way back
  CHECK(crowd.positions()[0].isApprox(Eigen::Vector2d(3, 0)));
  crowd.setTime(12.0 + 2.0);  // a whole walk later, where it was at 2 s
  CHECK(crowd.positions()[0].isApprox(Eigen::Vector2d(2, 0)));
  Crowd late({walker({{0, 0}, {4, 0}}, 1.0, 3.0)});
  CHECK(late.positions()[0].isApprox(Eigen::Vector2d(3, 0)));
}

TEST_CASE("a ray meets the nearest person's disc, and the wall behind stays hidden") {
  Crowd crowd({walker({{3, 0}, {3, 0.001}}, 0.0), walker({{5, 0}, {5, 0.001}}, 0.0)});
  const auto hit = crowd.raycast({0, 0}, {1, 0}, 10.0);
  REQUIRE(hit);
  CHECK(*hit == Approx(3.0 - 0.2));
  CHECK_FALSE(crowd.raycast({0, 0}, {0, 1}, 10.0));
  CHECK_FALSE(crowd.raycast({0, 0}, {1, 0}, 2.0));  // beyond max range
  CHECK_FALSE(crowd.isFree({3.3, 0}, 0.2));
  CHECK(crowd.isFree({3.5, 0}, 0.2));
  auto wall = std::make_shared<SegmentWorld>(std::vector<Segment>{{{8, -5}, {8, 5}}});
  WorldWithPeople scene(wall, crowd);
  CHECK(*scene.raycast({0, 0}, {1, 0}, 20.0) == Approx(2.8));
  CHECK(*scene.raycast({0, 0.5}, {1, 0}, 20.0) == Approx(8.0));
}

TEST_CASE("a person's path needs two points of two coordinates") {
  CHECK_THROWS_AS(Crowd({walker({{0, 0}})}), options::Error);
  CHECK_THROWS_AS(Crowd({walker({{0, 0}, {1, 2, 3}})}), options::Error);
}

TEST_CASE("the simulated lidar sees a person cross in front of the robot, then the wall again") {
  SimOptions o;
  o.world.segments_file = "built in the test";
  o.initial_pose_xyyaw = {0, 0, 0};
  o.lidar.range_noise_m = 0.0;
  o.lidar.dropout_probability = 0.0;
  o.lidar.mount_xyyaw = {0, 0, 0};
  // Across the beam ahead, 3 m away, from y = -2 to y = 2 at 1 m/s: in front at 2 s.
  o.people = {walker({{3, -2}, {3, 2}}, 1.0)};
  auto wall = std::make_shared<SegmentWorld>(std::vector<Segment>{{{8, -5}, {8, 5}}});
  Simulator sim(o, wall, 1'000'000'000);
  Scans out;
  sim.advanceTo(1'000'000'000 + secondsToUtime(3.9), out);
  REQUIRE(out.scans.size() >= 38);
  int person = 0, wall_seen = 0;
  for (const LaserScan& scan : out.scans) {
    const float r = rangeAhead(scan);
    if (r > 2.75f && r < 3.0f) ++person;  // the disc's near side, 2.8 m at its centre
    if (std::abs(r - 8.0f) < 0.05f) ++wall_seen;
  }
  // The disc (0.4 m wide) is in front for 0.4 s of the 3.9 s: about four scans of 10 Hz.
  CHECK(person >= 3);
  CHECK(person <= 6);
  CHECK(wall_seen >= 30);
  CHECK(rangeAhead(out.scans.front()) == Approx(8.0f).margin(0.01));
}

}  // namespace cairn::sim
