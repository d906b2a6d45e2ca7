#pragma once

#include <memory>

#include "bus/runtime.h"
#include "control/deputy.h"

namespace cairn::procman {

// Wires a Deputy to the bus: PM_ORDERS in; PM_DEPUTY_INFO (1 Hz) and PM_OUTPUT out.
// At shutdown every command is stopped.
void attachDeputy(bus::Runtime& rt, std::shared_ptr<Deputy> deputy);

}  // namespace cairn::procman
