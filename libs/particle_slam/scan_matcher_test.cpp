#include "particle_slam/scan_matcher.h"

#include <cmath>

#include "core/angles.h"
#include "mapping/testing_world.h"
#include "testing/catch.h"

namespace cairn::particle_slam {
namespace {

namespace mt = mapping::testing;

struct Errors {
  double hill_climbing_m = 0.0;  // mean position error of GMapping's hill climbing
  double refined_m = 0.0;        // of the same matches refined on point-to-line distances
  double refined_yaw_rad = 0.0;
  int num_refined = 0;
};

// A map of the room from scans at three poses, then scans from poses between them matched
// from starts off by a few cm and a degree.
Errors matchErrors(const LineRefinementOptions& refine) {
  const mt::World room = mt::makeRoom();
  const mt::LidarModel lidar{360, 20.0};
  CowGrid grid(0.05);
  for (const Pose2& pose : {Pose2(-1.0, -1.0, 0.2), Pose2(0.0, -0.5, 0.4), Pose2(1.0, 0.0, 0.1)}) {
    grid.insertScan(mapping::transformRangeData(mt::simulateScan(room, pose, lidar), pose), 30.0);
  }
  const ScanMatcherOptions options;  // GMapping's
  const ScanMatcher matcher(options);
  Errors errors;
  const int n = 12;
  for (int i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / n;
    // Off the cell grid: fractions of a cell that differ from one pose to the next.
    const Pose2 truth(-0.83 + 1.7 * t, -0.77 + 0.6 * t, 0.21 + 0.1 * std::sin(7.0 * t));
    const Pose2 start = truth * Pose2(0.04 * std::cos(3.0 * i), 0.04 * std::sin(3.0 * i), degToRad(i % 2 ? 1.0 : -1.0));
    const MatchScan scan = makeMatchScan(mt::simulateScan(room, truth, lidar), 30.0, 0, 0.05);
    Pose2 match;
    matcher.optimize(grid, start, scan, &match);
    Pose2 refined;
    if (matcher.refineToLines(grid, match, scan, refine, &refined)) ++errors.num_refined;
    errors.hill_climbing_m += (match.translation() - truth.translation()).norm() / n;
    errors.refined_m += (refined.translation() - truth.translation()).norm() / n;
    errors.refined_yaw_rad += std::abs(angleDiff(refined.yaw(), truth.yaw())) / n;
  }
  return errors;
}

}  // namespace

TEST_CASE("point-to-line refinement places a scan to sub-cell precision where hill climbing stops cm away") {
  LineRefinementOptions refine;
  refine.iterations = 10;
  const Errors e = matchErrors(refine);
  INFO("hill climbing " << e.hill_climbing_m << " m, refined " << e.refined_m << " m, " << e.refined_yaw_rad
                        << " rad, " << e.num_refined << " refined");
  CHECK(e.num_refined == 12);
  CHECK(e.refined_m < 0.5 * e.hill_climbing_m);
  CHECK(e.refined_m < 0.01);
  CHECK(e.refined_yaw_rad < 0.005);
}

TEST_CASE("point-to-line refinement: off, or a result beyond max_shift_m, leaves the pose as it was") {
  LineRefinementOptions off;
  const Errors e_off = matchErrors(off);
  CHECK(e_off.num_refined == 0);
  CHECK(e_off.refined_m == Approx(e_off.hill_climbing_m));
  LineRefinementOptions tight;
  tight.iterations = 10;
  tight.max_shift_m = 1e-4;  // every refinement moves the matches more than this
  const Errors e_tight = matchErrors(tight);
  CHECK(e_tight.num_refined == 0);
  CHECK(e_tight.refined_m == Approx(e_tight.hill_climbing_m));
}

}  // namespace cairn::particle_slam
