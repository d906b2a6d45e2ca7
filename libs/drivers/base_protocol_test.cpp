#include "drivers/base_protocol.h"

#include "drivers/crc16.h"
#include "drivers/pwm_map.h"
#include "drivers/test_bytes.h"
#include "testing/catch.h"

namespace cairn::drivers::base {
namespace {

using drivers::testing::append;

Telemetry someTelemetry() {
  Telemetry t;
  t.device_time_ms = 123456;
  t.left_ticks = -2000000000;
  t.right_ticks = 77;
  t.left_current_ma = -350;
  t.right_current_ma = 420;
  t.left_pwm = -500;
  t.right_pwm = 999;
  t.flags = 0x05;
  return t;
}

bool sameTelemetry(const Telemetry& a, const Telemetry& b) {
  return a.device_time_ms == b.device_time_ms && a.left_ticks == b.left_ticks && a.right_ticks == b.right_ticks &&
         a.left_current_ma == b.left_current_ma && a.right_current_ma == b.right_current_ma &&
         a.left_pwm == b.left_pwm && a.right_pwm == b.right_pwm && a.flags == b.flags;
}

}  // namespace

TEST_CASE("CRC-16/CCITT-FALSE has its catalogue check value") {
  const std::string check = "123456789";
  CHECK(crc16Ccitt(reinterpret_cast<const uint8_t*>(check.data()), check.size()) == 0x29B1);
}

TEST_CASE("every base message round-trips") {
  std::vector<uint8_t> bytes;
  append(bytes, encode(SetPwm{-1000, 250, 300}));
  append(bytes, encode(Stop{}));
  append(bytes, encode(GetInfo{}));
  append(bytes, encode(someTelemetry()));
  append(bytes, encode(Info{1, 2000, 50, "cairn-emulator"}));
  FrameDecoder decoder;
  std::vector<Frame> frames;
  decoder.feed(bytes.data(), bytes.size(), 42, &frames);
  REQUIRE(frames.size() == 5);
  const auto& pwm = std::get<SetPwm>(frames[0].message);
  CHECK(pwm.left == -1000);
  CHECK(pwm.right == 250);
  CHECK(pwm.watchdog_ms == 300);
  CHECK(std::holds_alternative<Stop>(frames[1].message));
  CHECK(std::holds_alternative<GetInfo>(frames[2].message));
  CHECK(sameTelemetry(std::get<Telemetry>(frames[3].message), someTelemetry()));
  const auto& info = std::get<Info>(frames[4].message);
  CHECK(info.ticks_per_revolution == 2000);
  CHECK(info.name == "cairn-emulator");
  CHECK(frames[0].utime == 42);
  CHECK(decoder.stats().badFrames() == 0);
}

TEST_CASE("the CRC rejects every single bit flip of a telemetry frame") {
  const auto frame = encode(someTelemetry());
  for (size_t byte = 2; byte < frame.size(); ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      auto bad = frame;
      bad[byte] ^= static_cast<uint8_t>(1 << bit);
      FrameDecoder decoder;
      std::vector<Frame> frames;
      decoder.feed(bad.data(), bad.size(), 0, &frames);
      CHECK(frames.empty());
      CHECK(decoder.stats().badFrames() >= 1);
    }
  }
}

TEST_CASE("the base decoder resynchronises after garbage and a corrupted frame") {
  std::mt19937 rng(3);
  std::vector<uint8_t> bytes = drivers::testing::randomBytes(rng, 37);
  append(bytes, encode(someTelemetry()));
  auto bad = encode(someTelemetry());
  bad[9] ^= 0x10;
  append(bytes, bad);
  append(bytes, {0xAA, 0x55, 0x81});  // a frame cut short
  append(bytes, encode(someTelemetry()));
  FrameDecoder decoder;
  std::vector<Frame> frames;
  for (size_t i = 0; i < bytes.size(); i += 3) decoder.feed(&bytes[i], std::min<size_t>(3, bytes.size() - i), 0, &frames);
  REQUIRE(frames.size() == 2);
  CHECK(sameTelemetry(std::get<Telemetry>(frames[1].message), someTelemetry()));
  CHECK(decoder.stats().badFrames() >= 2);
}

TEST_CASE("32-bit tick counters unwrap into 64 bits in both directions") {
  TickUnwrapper unwrap;
  CHECK(unwrap.update(2147483600) == 2147483600);
  CHECK(unwrap.update(-2147483600) == 2147483600LL + 96);
  CHECK(unwrap.update(2147483600) == 2147483600);
  unwrap.rebase();  // the base rebooted: its counter starts again at 0
  CHECK(unwrap.update(5) == 2147483600);
  CHECK(unwrap.update(15) == 2147483610);
}

TEST_CASE("the PWM map has a dead band and saturates and inverts") {
  PwmMap map({40, 1.2});
  CHECK(map.speedOf(30) == 0.0);
  CHECK(map.speedOf(1000) == Approx(1.2));
  CHECK(map.speedOf(-520) == Approx(-0.6));
  CHECK(map.dutyOf(0.6) == 520);
  CHECK(map.dutyOf(-5.0) == -1000);
  CHECK(map.dutyOf(0.0) == 0);
  for (double v = -1.2; v <= 1.2; v += 0.05) CHECK(map.speedOf(map.dutyOf(v)) == Approx(v).margin(0.0013));
}

}  // namespace cairn::drivers::base
