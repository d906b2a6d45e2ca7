#include "eval/relations_metric.h"

#include <cmath>

#include "core/angles.h"
#include "testing/catch.h"

using namespace cairn;
using namespace cairn::eval;

namespace {

io::Trajectory circle(double yaw_drift_per_pose) {
  io::Trajectory trajectory;
  for (int i = 0; i < 20; ++i) {
    const double a = 0.3 * i;
    trajectory.push_back({1000000 + 100000 * i, Pose2(std::sin(a), 1 - std::cos(a), a + yaw_drift_per_pose * i)});
  }
  return trajectory;
}

}  // namespace

TEST_CASE("relations taken from the trajectory itself score zero") {
  const auto truth = circle(0.0);
  std::vector<io::Relation> relations;
  for (size_t i = 0; i + 3 < truth.size(); ++i) {
    relations.push_back({truth[i].utime, truth[i + 3].utime, truth[i].pose.between(truth[i + 3].pose)});
  }
  const auto result = evaluateRelations(truth, relations, {});
  CHECK(result.used == relations.size());
  CHECK(result.missing == 0);
  CHECK(result.translation_m.mean == Approx(0).margin(1e-12));
  CHECK(result.rotation_deg.max == Approx(0).margin(1e-9));
}

TEST_CASE("relation errors follow the forward convention inv(X1) * X2, with wrapped angles") {
  const io::Trajectory trajectory = {{0, Pose2(0, 0, 0)}, {10, Pose2(1, 0, kPi / 2)}, {20, Pose2(1, 1, kPi / 2)}};
  const std::vector<io::Relation> relations = {
      {0, 10, Pose2(1, 0, kPi / 2)},           // exact
      {10, 20, Pose2(1, 0.5, 0)},              // estimate is (1, 0, 0): 0.5 m off
      {0, 20, Pose2(1, 1, -kPi + 0.1)},        // yaw error wraps
      {0, 999, Pose2()}};                      // stamp not in the trajectory
  const auto result = evaluateRelations(trajectory, relations, {Lookup::kNearest, 0});
  CHECK(result.used == 3);
  CHECK(result.missing == 1);
  // rotation errors: 0, 0, |wrap(pi/2 - (-pi + 0.1))| = |wrap(3pi/2 - 0.1)| = pi/2 + 0.1
  const double e3 = radToDeg(kPi / 2 + 0.1);
  CHECK(result.rotation_deg.mean == Approx(e3 / 3));
  CHECK(result.rotation_deg.max == Approx(e3));
  CHECK(result.translation_m.mean == Approx(0.5 / 3));
  CHECK(result.translation_m.std == Approx(std::sqrt((2 * std::pow(0.5 / 3, 2) + std::pow(1.0 / 3, 2)) / 3)));
  CHECK(result.translation_sq_m2.mean == Approx(0.25 / 3));
}
