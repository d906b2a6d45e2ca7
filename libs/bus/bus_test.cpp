#include "bus/memory_bus.h"

#include <stdexcept>

#include "cairn/pose2_stamped_t.hpp"
#include "cairn/twist_command_t.hpp"
#include "testing/catch.h"

namespace cairn::bus {

TEST_CASE("typed messages reach every matching subscriber in order") {
  MemoryBus bus;
  std::vector<double> got_exact, got_pattern;
  bus.subscribe<cairn::twist_command_t>("CMD_VEL", [&](const auto& msg) { got_exact.push_back(msg.vx_mps); });
  bus.subscribe<cairn::twist_command_t>("CMD_.*", [&](const auto& msg) { got_pattern.push_back(msg.vx_mps); });
  for (int i = 0; i < 3; ++i) {
    cairn::twist_command_t cmd{};
    cmd.vx_mps = i;
    bus.publish("CMD_VEL", cmd);
  }
  CHECK(bus.handleAll() == 3);
  CHECK(got_exact == std::vector<double>{0, 1, 2});
  CHECK(got_pattern == got_exact);
  CHECK(bus.stats("CMD_VEL")->published == 3);
  CHECK(bus.stats("CMD_VEL")->received == 3);  // each message once, however many subscriptions
}

TEST_CASE("patterns match whole channel names only") {
  MemoryBus bus;
  int count = 0;
  bus.subscribeRaw("POSE", [&](const RawMessage&) { ++count; });
  const uint8_t byte = 0;
  bus.publishRaw("POSE_MAP", &byte, 1);
  bus.publishRaw("POSE", &byte, 1);
  bus.handleAll();
  CHECK(count == 1);
}

TEST_CASE("undecodable bytes are counted, not delivered") {
  MemoryBus bus;
  int delivered = 0;
  bus.subscribe<cairn::pose2_stamped_t>("POSE", [&](const auto&) { ++delivered; });
  const std::vector<uint8_t> garbage{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
  bus.inject("POSE", 0, garbage.data(), static_cast<int>(garbage.size()));
  // A valid message of another type has the wrong fingerprint.
  cairn::twist_command_t other{};
  std::vector<uint8_t> bytes(static_cast<size_t>(other.getEncodedSize()));
  other.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  bus.inject("POSE", 0, bytes.data(), static_cast<int>(bytes.size()));
  bus.inject("POSE", 0, nullptr, 0);
  bus.handleAll();
  CHECK(delivered == 0);
  CHECK(bus.stats("POSE")->decode_errors == 3);
  CHECK(bus.stats("POSE")->received == 3);
}

TEST_CASE("a throwing handler is counted and the others still run") {
  MemoryBus bus;
  int after = 0;
  bus.subscribe<cairn::twist_command_t>("CMD_VEL", [](const auto&) { throw std::runtime_error("boom"); });
  bus.subscribe<cairn::twist_command_t>("CMD_VEL", [&](const auto&) { ++after; });
  bus.publish("CMD_VEL", cairn::twist_command_t{});
  bus.publish("CMD_VEL", cairn::twist_command_t{});
  bus.handleAll();
  CHECK(after == 2);
  CHECK(bus.stats("CMD_VEL")->handler_errors == 2);
}

TEST_CASE("latency is receive time minus message time") {
  MemoryBus bus;
  bus.subscribe<cairn::twist_command_t>("CMD_VEL", [](const auto&) {});
  cairn::twist_command_t cmd{};
  cmd.utime = 1'000'000;
  bus.setNow(1'250'000);
  bus.publish("CMD_VEL", cmd);
  bus.handleAll();
  CHECK(bus.stats("CMD_VEL")->latencyMean() == Approx(0.25));
  bus.countDropped("CMD_VEL", "test");
  CHECK(bus.stats("CMD_VEL")->dropped == 1);
}

}  // namespace cairn::bus
