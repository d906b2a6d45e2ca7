#pragma once

#include "bus/runtime.h"
#include "localizer_options.h"

namespace cairn::localizer {

// Wires a localizer to the bus: the map from process.map_file; odometry, scans and
// INITIAL_POSE in; POSE_LOCALIZED (every scan, once a pose exists), TF_MAP_ODOM and
// LOCALIZATION_STATUS out. A map that does not load leaves the process up, reporting
// state "no_map" with the reason.
void attachLocalizer(bus::Runtime& rt, const LocalizerProcessOptions& options);

}  // namespace cairn::localizer
