#pragma once

// A map for localization made from the simulator's world, for tests and benchmarks on
// simulated logs (map_in_log.h reads the mapper's output from a log).

#include <string>

#include "localization/localization_map.h"
#include "sim/world.h"

namespace cairn::localizer {

// Cells a surface passes through (within half a diagonal of the centre) are occupied; free space reachable from
// `reachable_from` (4-connected) is free; the rest (outside the building) unknown.
localization::LocalizationMap worldMap(const sim::World& world, const Eigen::Vector2d& reachable_from,
                                       double resolution_m, double margin_m = 1.0);

}  // namespace cairn::localizer
