#include "planning/rrt_connect_planner.h"

#include <mutex>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>


namespace cairn::planning {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

Eigen::Vector2d toPoint(const ob::State* state) {
  const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
  return {s->values[0], s->values[1]};
}

void seedOmplOnce(int seed) {
  static std::once_flag once;
  std::call_once(once, [seed] {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed) + 1u);  // OMPL rejects seed 0
  });
}

}  // namespace

RrtConnectPlanner::RrtConnectPlanner(GlobalPlannerOptions options) : SearchPlanner("rrt_connect", std::move(options)) {
  seedOmplOnce(this->options().seed);
}

PlanStatus RrtConnectPlanner::search(const Traversability& traversable, const Eigen::Vector2d& start,
                                     const Eigen::Vector2d& goal, Path2* path) const {
  const Costmap& costmap = traversable.costmap();
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  for (int axis = 0; axis < 2; ++axis) {
    bounds.setLow(axis, costmap.origin()[axis]);
    bounds.setHigh(axis, costmap.maxCorner()[axis]);
  }
  space->setBounds(bounds);
  og::SimpleSetup setup(space);
  const ob::SpaceInformationPtr& si = setup.getSpaceInformation();
  setup.setStateValidityChecker([&traversable](const ob::State* s) { return traversable(toPoint(s)); });
  si->setStateValidityCheckingResolution(0.5 * costmap.resolution() / space->getMaximumExtent());
  auto rrt = std::make_shared<og::RRTConnect>(si);
  rrt->setRange(options().rrt_range_m);
  setup.setPlanner(rrt);
  ob::ScopedState<> from(space), to(space);
  from[0] = start.x();
  from[1] = start.y();
  to[0] = goal.x();
  to[1] = goal.y();
  setup.setStartAndGoalStates(from, to);
  try {
    const ob::PlannerStatus status = setup.solve(options().timeout_s);
    if (status == ob::PlannerStatus::TIMEOUT || status == ob::PlannerStatus::APPROXIMATE_SOLUTION) return PlanStatus::kTimeout;
    if (status != ob::PlannerStatus::EXACT_SOLUTION) return PlanStatus::kNoPath;
    og::PathGeometric& geometric = setup.getSolutionPath();
    og::PathSimplifier(si).reduceVertices(geometric);
    for (const ob::State* s : geometric.getStates()) path->push_back(toPoint(s));
    return PlanStatus::kSolved;
  } catch (const ompl::Exception&) {
    return PlanStatus::kNoPath;
  }
}

}  // namespace cairn::planning
