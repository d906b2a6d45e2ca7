#pragma once

#include <string>

#include "bus/bus.h"
#include "core/odometry_gate.h"

namespace cairn::bus {

// Passes one odometry pose through the gate (core/odometry_gate.h); a jump is dropped and
// counted on `channel`, an adopted discontinuity is logged. True when the pose may be used.
bool admitOdometry(Bus& bus, OdometryGate& gate, const std::string& channel, Utime utime, const Pose2& pose);

}  // namespace cairn::bus
