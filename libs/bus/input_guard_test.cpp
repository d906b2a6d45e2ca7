#include "bus/input_guard.h"

#include <cmath>
#include <limits>

#include "bus/memory_bus.h"
#include "cairn/laser_scan_t.hpp"
#include "cairn/pose2_stamped_t.hpp"
#include "testing/catch.h"

namespace cairn::bus {
namespace {

constexpr Utime kT0 = 1'700'000'000'000'000;

pose2_stamped_t pose(Utime utime, double x = 0.0) {
  pose2_stamped_t msg{};
  msg.utime = utime;
  msg.x_m = x;
  return msg;
}

// A bus whose clock is at kT0 and a subscriber that records the stamps it got.
struct Rig {
  MemoryBus bus;
  std::vector<Utime> got;
  int raw = 0;
  Rig() {
    bus.setNow(kT0);
    bus.subscribe<pose2_stamped_t>("POSE", [this](const pose2_stamped_t& msg) { got.push_back(msg.utime); });
    bus.subscribeRaw("POSE", [this](const RawMessage&) { ++raw; });
  }
  void send(const pose2_stamped_t& msg) {
    bus.publish("POSE", msg);
    bus.handleAll();
  }
  const ChannelStats& stats() const { return *bus.stats("POSE"); }
};

}  // namespace

TEST_CASE("one far-future stamp is rejected and does not become the channel's newest") {
  Rig rig;
  rig.send(pose(kT0));
  rig.send(pose(kT0 + 4'000'000'000'000'000));  // the year 2096
  for (int i = 1; i <= 5; ++i) rig.send(pose(kT0 + i * 100'000));
  CHECK(rig.got.size() == 6);
  CHECK(rig.got.back() == kT0 + 500'000);
  CHECK(rig.stats().rejected_stamp == 1);
  CHECK(rig.stats().received == 7);
  CHECK(rig.raw == 7);  // raw subscribers see everything
  CHECK(rig.stats().last_problem.find("ahead of the clock") != std::string::npos);
}

TEST_CASE("a far-future first message is rejected against the bus clock") {
  Rig rig;
  rig.send(pose(kT0 + 3600'000'000));
  rig.send(pose(kT0));
  CHECK(rig.got == std::vector<Utime>{kT0});
  CHECK(rig.stats().rejected_stamp == 1);
}

TEST_CASE("a clock that really jumped is followed after three agreeing messages") {
  Rig rig;
  rig.send(pose(kT0));
  const Utime jumped = kT0 + 120'000'000;  // a host two minutes ahead
  for (int i = 0; i < 5; ++i) rig.send(pose(jumped + i * 100'000));
  CHECK(rig.stats().rejected_stamp == 2);
  CHECK(rig.stats().clock_jumps == 1);
  CHECK(rig.got == std::vector<Utime>{kT0, jumped + 200'000, jumped + 300'000, jumped + 400'000});
}

TEST_CASE("stamps at the ends of int64 neither overflow the guard nor the latency") {
  // A decoded stamp may be anything. Once a clock at INT64_MAX - 5 is followed, stamps up to
  // INT64_MAX are within the lead (an int64 sum would wrap and reject them), and INT64_MIN
  // passes as a stamp from the distant past, its latency finite.
  constexpr Utime kMax = std::numeric_limits<Utime>::max();
  Rig rig;
  for (int i = 0; i < 3; ++i) rig.send(pose(kMax - 5 + i));
  CHECK(rig.stats().clock_jumps == 1);
  rig.send(pose(kMax));
  CHECK(rig.got.back() == kMax);
  rig.send(pose(std::numeric_limits<Utime>::min()));
  CHECK(rig.got.back() == std::numeric_limits<Utime>::min());
  CHECK(std::isfinite(rig.stats().latency_max_s));
}

TEST_CASE("stamps that lead the clock by a simulator's step stay accepted") {
  // A live simulator at 4x: its stamps run ahead of the wall clock, 0.4 s per 0.1 s tick.
  Rig rig;
  for (int i = 0; i < 200; ++i) rig.send(pose(kT0 + i * 400'000));
  CHECK(rig.got.size() == 200);
  CHECK(rig.stats().rejected_stamp == 0);
}

TEST_CASE("non-finite values are rejected before any typed handler and counted once") {
  Rig rig;
  int second = 0;
  rig.bus.subscribe<pose2_stamped_t>("POSE", [&](const pose2_stamped_t&) { ++second; });
  rig.send(pose(kT0, std::numeric_limits<double>::quiet_NaN()));
  rig.send(pose(kT0, 1.0));
  CHECK(rig.got.size() == 1);
  CHECK(second == 1);
  CHECK(rig.stats().rejected_non_finite == 1);
  CHECK(rig.stats().received == 2);
  CHECK(rig.stats().last_problem == "not finite: x_m: nan");
}

TEST_CASE("a 42-byte scan that claims 100 million beams is a decode error, not an allocation") {
  MemoryBus bus;
  int got = 0;
  bus.subscribe<laser_scan_t>("SCAN", [&](const laser_scan_t&) { ++got; });
  laser_scan_t scan{};
  scan.utime = kT0;
  scan.frame_id = "laser";
  std::vector<uint8_t> bytes(static_cast<size_t>(scan.getEncodedSize()));
  scan.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  const size_t num_beams_at = 8 + 8 + 4 + 6 + 12;
  for (int32_t claimed : {100'000'000, std::numeric_limits<int32_t>::max(), -7}) {
    for (int i = 0; i < 4; ++i) bytes[num_beams_at + static_cast<size_t>(i)] = static_cast<uint8_t>(static_cast<uint32_t>(claimed) >> (24 - 8 * i));
    bus.inject("SCAN", kT0, bytes.data(), static_cast<int>(bytes.size()));
  }
  bus.handleAll();
  CHECK(got == 0);
  CHECK(bus.stats("SCAN")->decode_errors == 3);
  CHECK(bus.stats("SCAN")->last_problem.find("num_beams = -7") != std::string::npos);
}

TEST_CASE("channels nobody subscribes to are neither counted nor kept") {
  MemoryBus bus;
  bus.subscribe<pose2_stamped_t>("POSE", [](const pose2_stamped_t&) {});
  const auto bytes = [] {
    const pose2_stamped_t msg = pose(kT0);
    std::vector<uint8_t> b(static_cast<size_t>(msg.getEncodedSize()));
    msg.encode(b.data(), 0, static_cast<int>(b.size()));
    return b;
  }();
  for (int i = 0; i < 2000; ++i) bus.inject("NOISE_" + std::to_string(i), kT0, bytes.data(), static_cast<int>(bytes.size()));
  bus.handleAll();
  CHECK(bus.stats().empty());
}

TEST_CASE("a pattern that matches every name keeps a bounded table") {
  MemoryBus bus;
  int got = 0;
  bus.subscribeRaw(".*", [&](const RawMessage&) { ++got; });
  const uint8_t byte = 0;
  for (int i = 0; i < 2000; ++i) bus.inject("NAME_" + std::to_string(i), kT0, &byte, 1);
  bus.handleAll();
  CHECK(got == 2000);
  CHECK(bus.stats().size() <= 513);
  CHECK(bus.stats("(other channels)")->received == 2000 - 512);
}

}  // namespace cairn::bus
