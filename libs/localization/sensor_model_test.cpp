#include <cmath>
#include <random>

#include "core/angles.h"
#include "localization/beam_model.h"
#include "localization/likelihood_field_model.h"
#include "localization/testing_map.h"
#include "testing/catch.h"

namespace cairn::localization {
namespace {

// Marching in 1 mm steps: slow, obviously right.
double marchRay(const LocalizationMap& map, const Eigen::Vector2d& o, const Eigen::Vector2d& d, double max_range) {
  for (double t = 0.0; t <= max_range; t += 0.001) {
    const Eigen::Vector2d p = o + t * d;
    const Eigen::Array2i c = map.cellOf(p.x(), p.y());
    if (map.occupied(c.x(), c.y())) return t;
  }
  return max_range;
}

TEST_CASE("ray casting in the map agrees with fine marching") {
  const LocalizationMap room = testing::makeRoom();
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> ux(0.3, 11.7), uy(0.3, 8.7), ua(-kPi, kPi);
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector2d o(ux(rng), uy(rng));
    const double a = ua(rng);
    const Eigen::Vector2d d(std::cos(a), std::sin(a));
    REQUIRE(castRay(room, o, d, 12.0) == Approx(marchRay(room, o, d, 12.0)).margin(0.002));
  }
}

ScanBeams beamsAt(const LocalizationMap& map, const Pose2& pose, int max_beams) {
  std::mt19937_64 rng(1);
  const LaserScan scan = testing::simulateScan(map, pose, Pose2(0.1, 0.0, 0.0), 0.0, rng);
  BeamSelectionOptions options;
  options.max_beams = max_beams;
  return selectBeams(scan, Pose2(0.1, 0.0, 0.0), options);
}

TEMPLATE_TEST_CASE("both sensor models score the true pose above nearby wrong ones", "", LikelihoodFieldModel,
                   BeamModel) {
  const LocalizationMap room = testing::makeRoom();
  SensorModelOptions defaults;
  const auto model = [&] {
    if constexpr (std::is_same_v<TestType, BeamModel>) return BeamModel(defaults.beam, room);
    else return LikelihoodFieldModel(defaults.likelihood_field, room);
  }();
  const Pose2 truth(2.5, 3.0, 0.4);
  const ScanBeams beams = beamsAt(room, truth, 90);
  REQUIRE(beams.endpoints_base.size() == 90);
  const double at_truth = model.logLikelihood(truth, beams);
  for (const Pose2& wrong : {Pose2(2.8, 3.0, 0.4), Pose2(2.5, 2.7, 0.4), Pose2(2.5, 3.0, 0.6), Pose2(7.0, 4.0, -1.0)}) {
    CHECK(model.logLikelihood(wrong, beams) < at_truth);
  }
}

TEST_CASE("beam selection keeps valid returns evenly spaced and counts the rest") {
  LaserScan scan;
  scan.range_min_m = 0.1f;
  scan.range_max_m = 10.0f;
  for (int i = 0; i < 100; ++i) {
    scan.angles_rad.push_back(0.01f * i);
    float r = 5.0f;
    if (i % 10 == 1) r = std::nanf("");
    if (i % 10 == 2) r = 50.0f;
    if (i % 10 == 3) r = 0.01f;
    scan.ranges_m.push_back(r);
  }
  BeamSelectionOptions options;
  options.max_beams = 14;
  BeamCounts counts;
  const ScanBeams beams = selectBeams(scan, Pose2(), options, &counts);
  CHECK(counts.valid == 70);
  CHECK(counts.no_return == 10);
  CHECK(counts.invalid == 20);
  CHECK(beams.endpoints_base.size() == 14);
  CHECK(beams.max_range_angles_base_rad.size() == 2);

  LaserScan empty = scan;
  for (float& r : empty.ranges_m) r = std::nanf("");
  CHECK(selectBeams(empty, Pose2(), options, &counts).empty());
  CHECK(counts.invalid == 100);
}

}  // namespace
}  // namespace cairn::localization
