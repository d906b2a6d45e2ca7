#pragma once

#include <string>

#include "bus/bus.h"
#include "cairn/process_status_t.hpp"

namespace cairn::bus {

// The heartbeat message of a process from its bus counters.
cairn::process_status_t makeProcessStatus(const Bus& bus, const std::string& name, const std::string& host, int pid,
                                          bool offline, double uptime_s, const std::string& state);

}  // namespace cairn::bus
