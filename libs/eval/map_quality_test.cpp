#include "eval/map_quality.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

#include "eval/map_test_support.h"
#include "testing/catch.h"

using namespace cairn;
using namespace cairn::eval;
using namespace cairn::eval::testing;

namespace {

// Two rooms joined by a corridor: walls of several lengths and directions.
core::GridMap building(double tilt_rad = 0.0) {
  core::GridMap map = unknownMap(200, 140);
  // Drawn about the centre, so a tilt turns the building in place.
  const Eigen::Vector2d c(100, 70);
  // Sub-cell coordinates (8 fractional bits), so the drawn lines have the tilt.
  constexpr int kShift = 8;
  const auto at = [&](double x, double y) {
    const Eigen::Vector2d p = c + Eigen::Rotation2D<double>(tilt_rad) * (Eigen::Vector2d(x, y) - c);
    return cv::Point(static_cast<int>(std::lround(p.x() * (1 << kShift))), static_cast<int>(std::lround(p.y() * (1 << kShift))));
  };
  const auto polygon = [&](std::vector<cv::Point> points, int value, bool fill) {
    std::vector<std::vector<cv::Point>> polys{std::move(points)};
    if (fill) cv::fillPoly(view(map), polys, cv::Scalar(value), cv::LINE_8, kShift);
    else cv::polylines(view(map), polys, true, cv::Scalar(value), 1, cv::LINE_8, kShift);
  };
  const std::vector<cv::Point> outline = {at(20, 20), at(180, 20), at(180, 120), at(20, 120)};
  polygon(outline, 0, true);
  polygon(outline, 100, false);
  // A corridor along y = 60..80 between two halves.
  cv::line(view(map), at(20, 60), at(150, 60), cv::Scalar(100), 1, cv::LINE_8, kShift);
  cv::line(view(map), at(50, 80), at(180, 80), cv::Scalar(100), 1, cv::LINE_8, kShift);
  return map;
}

}  // namespace

TEST_CASE("a perfect map scores precision and recall 1, no slope error, and the truth's own wall metrics") {
  const core::GridMap truth = building();
  const auto q = evaluateMap(truth, &truth, Pose2(), {});
  REQUIRE(q.match);
  CHECK(q.match->precision() == 1.0);
  CHECK(q.match->recall() == 1.0);
  REQUIRE(q.slope);
  CHECK(q.slope->matchedShare() == 1.0);
  CHECK(q.slope->error.max_deg == Approx(0).margin(0.05));
  CHECK(q.map.walls >= 6);
  CHECK(q.map.doubled_pairs == 0);
  CHECK(q.map.blurredShare() == 0.0);
  CHECK(q.map.parallelism.count >= 2);
  CHECK(q.map.parallelism.max_deg == Approx(0).margin(0.05));
  REQUIRE(q.truth);
  CHECK(q.truth->straightness_rms_m == Approx(q.map.straightness_rms_m));
}

TEST_CASE("a map turned by 3 degrees has 3 degrees of slope error and stays parallel") {
  const core::GridMap truth = building();
  const double tilt = 3.0 * M_PI / 180;
  const auto q = evaluateMap(building(tilt), &truth, Pose2(), {});
  REQUIRE(q.slope);
  CHECK(q.slope->matchedShare() > 0.9);
  CHECK(q.slope->error.rms_deg == Approx(3.0).margin(0.2));
  CHECK(q.map.parallelism.max_deg < 0.5);
  // The far ends of the walls move by more than the tolerance.
  CHECK(q.match->precision() < 0.9);
  // Given the turn as the map's frame, the map is right again.
  const Eigen::Vector2d c = truth.cellCenter(100, 70);  // OpenCV's pixel (100, 70): its centre
  const Pose2 T_truth_map = Pose2(c, 0) * Pose2(0, 0, -tilt) * Pose2(-c, 0);
  const auto back = evaluateMap(building(tilt), &truth, T_truth_map, {});
  CHECK(back.slope->error.rms_deg < 0.3);
  CHECK(back.match->precision() > 0.99);
}

TEST_CASE("a doubled wall shows as blurred cells without ground truth") {
  core::GridMap map = building();
  // The south wall seen a second time 0.15 m further out, from inside the building.
  fillRect(map, {20, 17}, {180, 19}, 0);
  drawLine(map, {40, 17}, {160, 17});
  const auto q = evaluateMap(map, nullptr, Pose2(), {});
  CHECK_FALSE(q.match);
  CHECK(q.map.doubled_pairs == 1);
  // Both lines over their 121-cell overlap, of all cells on walls.
  CHECK(q.map.blurred_cells == 2 * 121);
  CHECK(q.map.blurredShare() == Approx(242.0 / q.map.wall_cells));
  REQUIRE(q.map.doubled.size() == 1);
  CHECK(q.map.doubled[0].separation_m == Approx(0.15).margin(0.002));
}

TEST_CASE("empty maps, grids that are not valid and bad options are refused") {
  const core::GridMap truth = building();
  core::GridMap empty;
  CHECK_THROWS_AS(evaluateMap(empty, &truth, Pose2(), {}), std::invalid_argument);
  core::GridMap broken = truth;
  broken.cells.pop_back();
  CHECK_THROWS_AS(evaluateMap(broken, nullptr, Pose2(), {}), std::invalid_argument);
  CHECK_THROWS_AS(evaluateMap(truth, &broken, Pose2(), {}), std::invalid_argument);
  MapQualityOptions options;
  options.tolerance_cells = 0;
  CHECK_THROWS_AS(evaluateMap(truth, &truth, Pose2(), options), std::invalid_argument);
}
