#pragma once

// Procman's wire protocol: orders and deputy reports as LCM messages.

#include <string>
#include <vector>

#include "cairn/pm_deputy_info_t.hpp"
#include "cairn/pm_orders_t.hpp"
#include "control/deputy.h"
#include "core/time.h"

namespace cairn::procman {

cairn::pm_orders_t toMsg(Utime utime, const std::string& sheriff, const std::string& deployment,
                         const std::vector<CommandOrder>& orders);
// Orders that are malformed (no name, no command line, unknown restart policy) are
// left out and counted in *ignored.
std::vector<CommandOrder> fromMsg(const cairn::pm_orders_t& msg, int* ignored);

cairn::pm_deputy_info_t toMsg(Utime utime, const std::string& host, int pid, int64_t orders_received,
                              int64_t orders_ignored, const std::vector<DeputyCommandStatus>& statuses);
std::vector<DeputyCommandStatus> fromMsg(const cairn::pm_deputy_info_t& msg);

}  // namespace cairn::procman
