// cairn-planner: global planning (OMPL RRT-Connect or grid A*) on a costmap from MAP (or
// a map file) and the live scan, local control by a potential field or regulated pure
// pursuit, replanning and a stale-input watchdog (configs/planner.yaml).

#include <memory>

#include "bus/runtime.h"
#include "planner_node.h"

// What --help says.
const cairn::bus::ProcessInfo kInfo{
    "planner", "global planning on a costmap from MAP and the scan, local control to the goal",
    {"MAP", "GOAL", "POSE_MAP", "LIDAR_SCAN", "SONAR"},
    {"PATH", "CMD_VEL", "PLANNER_STATUS"}};

int main(int argc, char** argv) {
  return cairn::bus::runProcess(argc, argv, kInfo, [](cairn::bus::Runtime& rt) {
    const auto options = rt.loadOptions<cairn::planner::PlannerProcessOptions>();
    auto node = std::make_shared<cairn::planner::PlannerNode>(rt, options);
    rt.every(1.0 / options.control_rate_hz, [node] { node->control(); });
    rt.every(1.0, [node] { node->publishStatus(); });
    rt.onShutdown([node] { node->publishStatus(); });
  });
}
