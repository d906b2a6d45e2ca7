#include <cmath>
#include <limits>
#include <random>

#include "localization/distance_field.h"
#include "localization/likelihood_field_model.h"
#include "localization/testing_map.h"
#include "testing/catch.h"

namespace cairn::localization {
namespace {

double bruteForceDistance(const LocalizationMap& map, int x, int y, double cap) {
  double best = std::numeric_limits<double>::infinity();
  for (int oy = 0; oy < map.height; ++oy) {
    for (int ox = 0; ox < map.width; ++ox) {
      if (map.occupied(ox, oy)) best = std::min(best, std::hypot(ox - x, oy - y) * map.resolution_m);
    }
  }
  return std::min(best, cap);
}

LocalizationMap randomMap(int width, int height, double fill, std::mt19937_64& rng) {
  LocalizationMap map;
  map.width = width;
  map.height = height;
  map.resolution_m = 0.1;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < width * height; ++i) map.cells.push_back(unit(rng) < fill ? 100 : (unit(rng) < 0.2 ? -1 : 0));
  return map;
}

TEST_CASE("the distance field equals the brute-force nearest-obstacle distance in every cell") {
  std::mt19937_64 rng(3);
  for (double fill : {0.002, 0.02, 0.2}) {
    const LocalizationMap map = randomMap(37, 23, fill, rng);
    const DistanceField field(map, 1.5);
    int checked = 0;
    for (int y = 0; y < map.height; ++y) {
      for (int x = 0; x < map.width; ++x) {
        REQUIRE(field.at(x, y) == Approx(bruteForceDistance(map, x, y, 1.5)).margin(1e-5));
        ++checked;
      }
    }
    CHECK(checked == 37 * 23);
  }
}

TEST_CASE("a map with no obstacle is max distance everywhere, and so is outside the map") {
  LocalizationMap map;
  map.width = 5;
  map.height = 4;
  map.cells.assign(20, 0);
  const DistanceField field(map, 2.0);
  for (float d : field.distances()) CHECK(d == Approx(2.0));
  CHECK(field.at(-1, 0) == Approx(2.0));
}

TEST_CASE("the likelihood field's table matches the formula at brute-force distances of the room") {
  const LocalizationMap room = testing::makeRoom();
  LikelihoodFieldOptions options;
  const LikelihoodFieldModel model(options, room);
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> px(0, room.width - 1), py(0, room.height - 1);
  for (int i = 0; i < 200; ++i) {
    const int x = px(rng);
    const int y = py(rng);
    const double d = bruteForceDistance(room, x, y, options.max_distance_m);
    // One beam whose end point lies at the cell's centre, robot at the origin.
    ScanBeams beams;
    const Eigen::Vector2d c = room.cellCenter(x, y);
    beams.endpoints_base.push_back(c.cast<float>());
    REQUIRE(model.logLikelihood(Pose2(), beams) == Approx(model.logLikelihoodAtDistance(d)).margin(1e-5));
  }
}

}  // namespace
}  // namespace cairn::localization
