#pragma once

#include "planning/global_planner.h"

namespace cairn::planning {

double pathLength(const Path2& path);

// Greedy line-of-sight shortcuts: from each kept vertex, jump to the farthest later
// vertex whose straight segment is traversable and costs no more, in A*'s metric
// (length times 1 + cost_weight * cost / 252), than the stretch of path it replaces,
// so shortening never trades away clearance.
Path2 shortcutPath(const Path2& path, const Traversability& traversable, double cost_weight);

// Corner rounding by a few passes of Chaikin subdivision, kept only where the rounded
// segments stay traversable.
Path2 smoothPath(const Path2& path, const Traversability& traversable, int passes);

// The finishing both planners apply: shortcuts, then two passes of corner rounding.
Path2 simplifyPath(const Path2& path, const Traversability& traversable, double cost_weight);

// Points every step_m along the path (vertices kept), for following and deviation checks.
Path2 densifyPath(const Path2& path, double step_m);

}  // namespace cairn::planning
