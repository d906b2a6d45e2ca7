#pragma once

// Maps for localization made from other sources: the simulator's world (for tests and
// benchmarks on simulated logs) and the last MAP message of a log (the mapper's output).

#include <string>

#include "localization/localization_map.h"
#include "sim/world.h"

namespace cairn::localizer {

// Cells a surface passes through (within half a diagonal of the centre) are occupied; free space reachable from
// `reachable_from` (4-connected) is free; the rest (outside the building) unknown.
localization::LocalizationMap worldMap(const sim::World& world, const Eigen::Vector2d& reachable_from,
                                       double resolution_m, double margin_m = 1.0);

// The last `channel` occupancy_grid_t in an LCM log, as a trinary map. Throws
// std::runtime_error naming the log when there is none or it does not decode.
localization::LocalizationMap lastMapInLog(const std::string& log_path, const std::string& channel);

}  // namespace cairn::localizer
