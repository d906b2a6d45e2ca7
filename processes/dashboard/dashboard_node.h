#pragma once

#include "bus/runtime.h"
#include "dashboard_options.h"

namespace cairn::dashboard {

// Serves the page and its live view of the bus; browser requests become GOAL,
// INITIAL_POSE, PM_SHERIFF_COMMAND and teleop messages (only from sessions with the
// token), and each page may play an LCM log back for itself, off the bus.
// Throws options::Error when the page's files are incomplete (static_assets.h).
void attachDashboard(bus::Runtime& rt, const DashboardOptions& options);

}  // namespace cairn::dashboard
