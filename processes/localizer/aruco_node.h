#pragma once

#include "aruco_options.h"
#include "bus/runtime.h"

namespace cairn::localizer {

// Wires the ArUco mode to the bus. CAMERA_MARKERS go through a marker localizer
// (libs/markers; CAMERA_IMAGE instead for an image model, the CNN); with odometry the marker poses correct an OdometryFilter and
// POSE_LOCALIZED (with covariance) and TF_MAP_ODOM go out at every odometry message once
// the filter has a pose, so the pose is continuous between sightings; a marker pose the
// filter's gate rejects makes no jump. Without odometry (process.odometry_channel "")
// each marker pose that passes a PoseGate goes out at its image stamp. LOCALIZATION_STATUS
// and MARKER_LOCALIZER_STATUS (per-marker counts) once a second.
void attachArucoLocalizer(bus::Runtime& rt, const ArucoLocalizerProcessOptions& options);

}  // namespace cairn::localizer
