#include "landmarks/landmark_extractor.h"

#include <cmath>
#include <limits>

#include "core/angles.h"
#include "testing/catch.h"

namespace cairn::landmarks {
namespace {

struct Circle {
  Eigen::Vector2d centre;
  double radius;
  float intensity = 0.0f;
};

// A noiseless sweep in the sensor frame: circles in front of a wall at x = wall_x (if > 0).
LaserScan sweep(const std::vector<Circle>& circles, double wall_x, double fov, int beams, double first = 0.0) {
  LaserScan scan;
  scan.range_min_m = 0.1f;
  scan.range_max_m = 50.0f;
  const bool full = fov >= 2 * kPi;
  const double step = full ? fov / beams : fov / (beams - 1);
  for (int i = 0; i < beams; ++i) {
    const double a = wrapAngle((full ? first : -0.5 * fov) + step * i);
    const Eigen::Vector2d d(std::cos(a), std::sin(a));
    double range = std::numeric_limits<double>::infinity();
    float intensity = 0.0f;
    if (wall_x > 0 && d.x() > 1e-6) range = wall_x / d.x();
    for (const Circle& c : circles) {
      const double b = d.dot(c.centre), q = b * b - c.centre.squaredNorm() + c.radius * c.radius;
      if (q < 0 || b - std::sqrt(q) <= 0 || b - std::sqrt(q) >= range) continue;
      range = b - std::sqrt(q);
      intensity = c.intensity;
    }
    scan.angles_rad.push_back(static_cast<float>(a));
    scan.ranges_m.push_back(static_cast<float>(range));
    scan.time_offset_s.push_back(0.0f);
    scan.intensities.push_back(intensity);
  }
  return scan;
}

LandmarkExtractorOptions options() {
  LandmarkExtractorOptions o;
  o.max_range_m = 40.0;
  return o;
}

}  // namespace

TEST_CASE("a tree trunk in front of a wall is one landmark at its centre, with its diameter") {
  const Eigen::Vector2d centre(8.0 * std::cos(0.3), 8.0 * std::sin(0.3));
  const LandmarkScan out = extractLandmarks(sweep({{centre, 0.15}}, 15.0, kPi, 721), options());
  REQUIRE(out.observations.size() == 1);
  const LandmarkObservation& o = out.observations[0];
  CHECK(o.z.range_m == Approx(8.0).margin(0.03));
  CHECK(o.z.bearing_rad == Approx(0.3).margin(degToRad(0.25)));
  CHECK(o.diameter_m == Approx(0.3).margin(0.07));
  CHECK(out.max_range_m == 40.0);
  CHECK(out.min_bearing_rad == Approx(-kPi / 2).margin(1e-6));
}

TEST_CASE("walls, wide objects and objects against a wall are not landmarks") {
  ExtractorCounts counts;
  // A wall alone; a 2 m box; a pole touching the wall (no depth jump behind it).
  CHECK(extractLandmarks(sweep({}, 10.0, kPi, 361), options(), &counts).observations.empty());
  const Circle wide{{6.0, 2.0}, 1.0};
  const Circle against{{9.8, -3.0}, 0.2};
  CHECK(extractLandmarks(sweep({wide, against}, 10.0, kPi, 361), options(), &counts).observations.empty());
  CHECK(counts.too_large >= 2);  // the box and the wall (cut into pieces by what stands in front of it)
  CHECK(counts.not_free >= 1);
}

TEST_CASE("several poles in open ground are found, including one across the start of a full turn") {
  const std::vector<Circle> poles = {{{10.0, 0.0}, 0.1}, {{0.0, 7.0}, 0.2}, {{-5.0, -5.0}, 0.1}};
  // The first beam points at the first pole, so its returns sit at both ends of the sweep.
  const LaserScan scan = sweep(poles, 0.0, 2 * kPi, 1440, 0.0);
  const LandmarkScan out = extractLandmarks(scan, options());
  REQUIRE(out.observations.size() == 3);
  int near_zero = 0;
  for (const auto& o : out.observations) near_zero += std::abs(o.z.bearing_rad) < 0.01 ? 1 : 0;
  CHECK(near_zero == 1);
  CHECK(out.min_bearing_rad == Approx(-kPi));
}

TEST_CASE("a pole cut by the edge of a partial sweep is not a landmark") {
  const Circle at_edge{{0.0, 6.0}, 0.2};  // at +90 degrees, the last beam of a 180 degree sweep
  ExtractorCounts counts;
  CHECK(extractLandmarks(sweep({at_edge}, 0.0, kPi, 181), options(), &counts).observations.empty());
  CHECK(counts.not_free == 1);
}

TEST_CASE("with a minimum intensity only reflectors count") {
  const std::vector<Circle> poles = {{{6.0, 1.0}, 0.05, 900.0f}, {{6.0, -2.0}, 0.05, 100.0f}};
  auto o = options();
  CHECK(extractLandmarks(sweep(poles, 0.0, kPi, 721), o).observations.size() == 2);
  o.min_intensity = 500.0;
  ExtractorCounts counts;
  const auto out = extractLandmarks(sweep(poles, 0.0, kPi, 721), o, &counts);
  REQUIRE(out.observations.size() == 1);
  CHECK(out.observations[0].z.bearing_rad > 0);
  CHECK(counts.too_dim == 1);
}

TEST_CASE("the extractor reports its mount and refuses inconsistent options") {
  auto o = options();
  o.mount_xyyaw = {0.3, -0.1, 0.05};
  const auto out = extractLandmarks(sweep({}, 5.0, kPi, 11), o);
  CHECK(out.T_base_sensor.x() == 0.3);
  CHECK(out.T_base_sensor.yaw() == Approx(0.05));
  o.min_range_m = 50.0;
  CHECK_THROWS_AS(extractLandmarks(sweep({}, 5.0, kPi, 11), o), options::Error);
}

}  // namespace cairn::landmarks
