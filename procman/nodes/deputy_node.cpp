#include "nodes/deputy_node.h"

#include "control/monotonic_clock.h"

#include <unistd.h>

#include <chrono>

#include "nodes/procman_messages.h"
#include "cairn/pm_output_t.hpp"

namespace cairn::procman {
void attachDeputy(bus::Runtime& rt, std::shared_ptr<Deputy> deputy) {
  auto received = std::make_shared<int64_t>(0);
  auto ignored = std::make_shared<int64_t>(0);
  rt.bus().subscribe<cairn::pm_orders_t>("PM_ORDERS", [&rt, deputy, received, ignored](const cairn::pm_orders_t& msg) {
    int bad = 0;
    const auto orders = fromMsg(msg, &bad);
    ++*received;
    if (bad > 0) {
      *ignored += bad;
      rt.bus().countDropped("PM_ORDERS", std::to_string(bad) + " malformed command orders");
    }
    deputy->applyOrders(orders);
  });
  rt.every(0.05, [deputy] { deputy->tick(monotonicSeconds()); });
  rt.every(1.0, [&rt, deputy, received, ignored] {
    rt.bus().publish("PM_DEPUTY_INFO",
                     toMsg(rt.now(), deputy->host(), static_cast<int>(getpid()), *received, *ignored, deputy->statuses()));
  });
  rt.every(0.25, [&rt, deputy] {
    const auto lines = deputy->takeOutput();
    if (lines.empty()) return;
    cairn::pm_output_t msg;
    msg.utime = rt.now();
    msg.host = deputy->host();
    for (const auto& l : lines) {
      msg.command.push_back(l.command);
      msg.line.push_back(l.line);
    }
    msg.num_lines = static_cast<int32_t>(lines.size());
    rt.bus().publish("PM_OUTPUT", msg);
  });
  rt.onShutdown([deputy] { deputy->stopAll(10.0); });
}

}  // namespace cairn::procman
