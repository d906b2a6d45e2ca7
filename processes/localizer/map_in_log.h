#pragma once

// A map for localization from a log: the mapper's output, as cairn-map-export saves it.

#include <string>

#include "localization/localization_map.h"

namespace cairn::localizer {

// The last `channel` occupancy_grid_t in an LCM log, as a trinary map. Throws
// std::runtime_error naming the log when there is none or it does not decode.
localization::LocalizationMap lastMapInLog(const std::string& log_path, const std::string& channel);

}  // namespace cairn::localizer
