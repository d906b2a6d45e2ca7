#pragma once

#include "localization/localization_map.h"
#include "mapping/probability_grid.h"

namespace cairn::localization {

// The frozen map as the mapping library's probability grid, for its scan matchers:
// occupied 0.9, cells touching an occupied one 0.5 (a wider basin for the matchers),
// free 0.1, unknown left unknown (read as 0.1). Cell (x, y) is the map's cell (x, y).
mapping::ProbabilityGrid toProbabilityGrid(const LocalizationMap& map);

}  // namespace cairn::localization
