#include "drivers/witmotion.h"

#include <cmath>

#include "drivers/test_bytes.h"
#include "testing/catch.h"

namespace cairn::drivers::witmotion {
namespace {

using drivers::testing::append;

std::vector<uint8_t> group(double ax, double wz, double yaw) {
  std::vector<uint8_t> bytes;
  const int16_t accel[4] = {accelToRaw(ax), accelToRaw(0.0), accelToRaw(kGravity), 2512};
  const int16_t gyro[4] = {gyroToRaw(0.0), gyroToRaw(0.0), gyroToRaw(wz), 1210};
  const int16_t angle[4] = {0, 0, angleToRaw(yaw), 0};
  append(bytes, encode(kAcceleration, accel));
  append(bytes, encode(kAngularRate, gyro));
  append(bytes, encode(kAngle, angle));
  return bytes;
}

}  // namespace

TEST_CASE("a WitMotion frame has the documented layout and checksum") {
  const int16_t values[4] = {0x0102, -1, 0, 100};
  const auto frame = encode(kAcceleration, values);
  REQUIRE(frame.size() == kFrameSize);
  CHECK(frame[0] == 0x55);
  CHECK(frame[1] == 0x51);
  CHECK(frame[2] == 0x02);
  CHECK(frame[3] == 0x01);
  unsigned sum = 0;
  for (int i = 0; i < 10; ++i) sum += frame[i];
  CHECK(frame[10] == (sum & 0xFF));
}

TEST_CASE("a group of frames becomes one IMU sample within the sensor's resolution") {
  const auto bytes = group(1.5, 0.7, 2.0);
  FrameDecoder decoder;
  ImuAssembler assembler;
  std::vector<Frame> frames;
  decoder.feed(bytes.data(), bytes.size(), 99, &frames);
  REQUIRE(frames.size() == 3);
  std::optional<ImuSample> sample;
  for (const auto& f : frames) {
    if (auto s = assembler.add(f)) sample = s;
  }
  REQUIRE(sample);
  CHECK(sample->utime == 99);
  CHECK(sample->linear_acceleration_mps2[0] == Approx(1.5).margin(0.005));
  CHECK(sample->linear_acceleration_mps2[2] == Approx(kGravity).margin(0.005));
  CHECK(sample->angular_velocity_radps[2] == Approx(0.7).margin(0.0011));
  CHECK(sample->temperature_c == Approx(25.12));
  REQUIRE(sample->has_orientation);
  CHECK(2.0 * std::atan2(sample->orientation_wxyz[3], sample->orientation_wxyz[0]) == Approx(2.0).margin(1e-3));
}

TEST_CASE("the WitMotion checksum rejects bit flips and the decoder resynchronises") {
  const auto good = group(0.1, 0.2, 0.3);
  for (size_t byte = 0; byte < kFrameSize; ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      auto bad = std::vector<uint8_t>(good.begin(), good.begin() + kFrameSize);
      bad[byte] ^= static_cast<uint8_t>(1 << bit);
      FrameDecoder decoder;
      std::vector<Frame> frames;
      decoder.feed(bad.data(), bad.size(), 0, &frames);
      CHECK(frames.empty());
    }
  }
  std::mt19937 rng(5);
  std::vector<uint8_t> bytes = drivers::testing::randomBytes(rng, 50);
  append(bytes, good);
  append(bytes, {0x55, 0x51, 0x00});
  append(bytes, good);
  FrameDecoder decoder;
  std::vector<Frame> frames;
  decoder.feed(bytes.data(), bytes.size(), 0, &frames);
  // Random bytes can hold a valid-looking frame by chance; the six real ones all arrive.
  int real = 0;
  for (const auto& f : frames) real += f.type == kAngle && f.values[2] == angleToRaw(0.3) ? 1 : 0;
  CHECK(real == 2);
  CHECK(decoder.stats().badFrames() >= 1);
}

}  // namespace cairn::drivers::witmotion
