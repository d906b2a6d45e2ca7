#include "mapping/constraint_builder.h"

#include "core/angles.h"
#include "mapping/testing_world.h"
#include "testing/catch.h"

namespace cairn::mapping {

TEST_CASE("loop closure's precomputed grids are a bounded cache: dropped least recently used, rebuilt alike") {
  const testing::World room = testing::makeRoom();
  const testing::LidarModel lidar;
  const ProbabilityGrid grid =
      testing::mapFromPoses(room, {Pose2(0, 0, 0), Pose2(-2.0, -1.5, 1.0), Pose2(2.5, 2.5, -2.0)}, lidar);
  std::vector<Submap> submaps;
  for (int id = 0; id < 3; ++id) submaps.emplace_back(id, Pose2(), grid, 1, true);
  const Pose2 truth(-1.0, 0.5, 0.4);
  const PointCloud points = simulateScan(room, truth, lidar).returns;
  const Pose2 guess = truth * Pose2(0.3, -0.2, degToRad(5.0));

  const ConstraintBuilderOptions options;
  const size_t one_stack = FastCorrelativeScanMatcher(grid, options.fast_correlative_scan_matcher).memoryBytes();
  REQUIRE(one_stack > 0);
  ConstraintBuilder builder(options, one_stack);  // room for one submap's grids
  const std::optional<LoopClosure> first = builder.match(*builder.matcherFor(submaps[0]), submaps[0], guess, points);
  REQUIRE(first);
  builder.matcherFor(submaps[1]);
  builder.matcherFor(submaps[2]);
  CHECK(builder.matcherBytes() == 3 * one_stack);  // all held until trimmed
  builder.trimMatchers();
  CHECK(builder.matcherBytes() == one_stack);  // submap 2's, the last used
  CHECK(builder.numMatchersBuilt() == 3);
  builder.matcherFor(submaps[2]);
  CHECK(builder.numMatchersBuilt() == 3);  // still held
  const std::optional<LoopClosure> again = builder.match(*builder.matcherFor(submaps[0]), submaps[0], guess, points);
  CHECK(builder.numMatchersBuilt() == 4);  // rebuilt
  REQUIRE(again);
  CHECK(again->score == first->score);
  CHECK(again->T_submap_node.isApprox(first->T_submap_node, 0.0));
  CHECK(builder.numSearches() == 5);
}

}  // namespace cairn::mapping
