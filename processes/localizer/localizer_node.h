#pragma once

#include "bus/runtime.h"
#include "localizer_options.h"

namespace cairn::localizer {

// Wires a localizer to the bus: the map from process.map_file; odometry, scans and
// INITIAL_POSE in; POSE_LOCALIZED (every scan, once a pose exists), TF_MAP_ODOM and
// LOCALIZATION_STATUS out. A map that does not load (missing or corrupt PGM, YAML or state)
// throws options::Error naming the config, process.map_file and the reason: the process
// stops with exit code 2 (a localizer without a map is no localizer; procman's on_failure
// restarts or reports it).
void attachLocalizer(bus::Runtime& rt, const LocalizerProcessOptions& options);

}  // namespace cairn::localizer
