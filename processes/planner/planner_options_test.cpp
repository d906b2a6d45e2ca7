#include "planner_process_options.h"

#include "testing/catch.h"

namespace cairn::planner {

TEST_CASE("configs/planner.yaml sets every key and matches the defaults") {
  const auto loaded = options::loadFile<PlannerProcessOptions>("configs/planner.yaml");
  CHECK(options::toYaml(loaded) == options::toYaml(PlannerProcessOptions{}));
}

TEST_CASE("the planner test preset loads") {
  const auto loaded = options::loadFile<PlannerProcessOptions>("tests/planner/planner_sim.yaml");
  CHECK(loaded.channels.pose_type == "wheel_odometry_t");
}

TEST_CASE("bad planner options stop with the key named") {
  CHECK_THROWS_WITH(options::loadString<PlannerProcessOptions>("map_file: ''\n"), Catch::Contains("control_rate_hz"));
}

}  // namespace cairn::planner
