#include "drivers/rplidar_protocol.h"

#include "drivers/test_bytes.h"
#include "testing/catch.h"

namespace cairn::drivers::rplidar {
namespace {

using drivers::testing::append;

std::vector<uint8_t> scanStream(int nodes, int first = 0) {
  std::vector<uint8_t> bytes = encodeDescriptor(kNodeSize, true, kTypeScan);
  for (int i = first; i < first + nodes; ++i) {
    Sample s;
    s.angle_deg = (i % 400) * 0.9;
    s.distance_mm = 1000.0 + i;
    s.quality = 47;
    s.start = i % 400 == 0;
    append(bytes, encodeScanNode(s));
  }
  return bytes;
}

std::array<uint16_t, 32> distances(int base) {
  std::array<uint16_t, 32> d{};
  for (int k = 0; k < 32; ++k) d[k] = static_cast<uint16_t>(base + k);
  return d;
}

}  // namespace

TEST_CASE("requests carry the XOR checksum and decode on the device side") {
  CHECK(encodeRequest(kCmdGetHealth) == std::vector<uint8_t>{0xA5, 0x52});
  const auto motor = encodeMotorPwmRequest(660);
  CHECK(motor == std::vector<uint8_t>{0xA5, 0xF0, 0x02, 0x94, 0x02, static_cast<uint8_t>(0xA5 ^ 0xF0 ^ 0x02 ^ 0x94 ^ 0x02)});
  std::vector<uint8_t> stream{0x00, 0x13};  // garbage first
  append(stream, motor);
  append(stream, encodeExpressScanRequest());
  append(stream, encodeRequest(kCmdStop));
  RequestDecoder decoder;
  std::vector<Request> requests;
  decoder.feed(stream.data(), stream.size(), &requests);
  REQUIRE(requests.size() == 3);
  CHECK(requests[0].command == kCmdSetMotorPwm);
  CHECK(requests[0].payload == std::vector<uint8_t>{0x94, 0x02});
  CHECK(requests[1].command == kCmdExpressScan);
  CHECK(requests[2].command == kCmdStop);
  CHECK(decoder.stats().garbage_runs == 1);
}

TEST_CASE("device info and health round-trip through their descriptors") {
  DeviceInfo info;
  info.model = 0x28;
  info.firmware_major = 1;
  info.firmware_minor = 29;
  info.hardware = 7;
  for (int i = 0; i < 16; ++i) info.serial[i] = static_cast<uint8_t>(i * 17);
  std::vector<uint8_t> bytes = encodeDescriptor(kInfoSize, false, kTypeInfo);
  append(bytes, encodeInfo(info));
  ResponseDecoder decoder;
  ResponseDecoder::Output out;
  decoder.expect(ResponseDecoder::Expect::kInfo);
  decoder.feed(bytes.data(), bytes.size(), 5, &out);
  REQUIRE(out.info);
  CHECK(*out.info == info);
  CHECK(decoder.expecting() == ResponseDecoder::Expect::kNothing);

  bytes = encodeDescriptor(kHealthSize, false, kTypeHealth);
  append(bytes, encodeHealth({2, 0x1234}));
  decoder.expect(ResponseDecoder::Expect::kHealth);
  decoder.feed(bytes.data(), bytes.size(), 6, &out);
  REQUIRE(out.health);
  CHECK(out.health->status == 2);
  CHECK(out.health->error_code == 0x1234);
}

TEST_CASE("standard scan nodes round-trip at q6 angle and q2 distance resolution") {
  const auto bytes = scanStream(800);
  ResponseDecoder decoder;
  decoder.expect(ResponseDecoder::Expect::kScan);
  ResponseDecoder::Output out;
  // Byte by byte: the decoder must not depend on how reads split the stream.
  for (size_t i = 0; i < bytes.size(); ++i) decoder.feed(&bytes[i], 1, static_cast<Utime>(i), &out);
  REQUIRE(out.samples.size() == 800);
  for (int i = 0; i < 800; ++i) {
    CHECK(out.samples[i].angle_deg == Approx((i % 400) * 0.9).margin(1.0 / 128));
    CHECK(out.samples[i].distance_mm == 1000.0 + i);
    CHECK(out.samples[i].quality == 47);
    CHECK(out.samples[i].start == (i % 400 == 0));
  }
  CHECK(decoder.stats().badFrames() == 0);
}

TEST_CASE("standard scan resynchronises after garbage") {
  std::vector<uint8_t> bytes = scanStream(100);
  std::vector<uint8_t> garbage{0xFF, 0xFE, 0x00, 0x00, 0xFF, 0x10, 0x22};  // fails the check bits
  bytes.insert(bytes.begin() + 7 + 5 * 50 + 2, garbage.begin(), garbage.end());
  ResponseDecoder decoder;
  decoder.expect(ResponseDecoder::Expect::kScan);
  ResponseDecoder::Output out;
  decoder.feed(bytes.data(), bytes.size(), 0, &out);
  CHECK(decoder.stats().badFrames() >= 1);
  // The last 40 nodes arrive intact whatever happened around the garbage.
  REQUIRE(out.samples.size() >= 40);
  CHECK(out.samples.back().distance_mm == 1099.0);
  CHECK(out.samples[out.samples.size() - 40].distance_mm == 1060.0);
}

TEST_CASE("express capsules decode one capsule late with interpolated angles") {
  std::vector<uint8_t> bytes = encodeDescriptor(kCapsuleSize, true, kTypeExpressScan);
  std::array<uint8_t, 32> offsets{};
  offsets[3] = 0x21;  // 33/8 degrees, the bits split across fields
  for (int c = 0; c < 4; ++c) append(bytes, encodeExpressCapsule(350.0 + 28.8 * c, c == 0, distances(1000 * (c + 1)), offsets));
  ResponseDecoder decoder;
  decoder.expect(ResponseDecoder::Expect::kExpressScan);
  ResponseDecoder::Output out;
  decoder.feed(bytes.data(), bytes.size(), 0, &out);
  REQUIRE(out.samples.size() == 3 * 32);
  CHECK(out.samples[0].distance_mm == 1000);
  CHECK(out.samples[0].angle_deg == Approx(350.0).margin(0.02));
  CHECK(out.samples[1].angle_deg == Approx(350.9).margin(0.02));
  CHECK(out.samples[3].angle_deg == Approx(350.0 + 2.7 - 33.0 / 8).margin(0.02));
  CHECK(out.samples[40].distance_mm == 2008);
  // Exactly one revolution start: where the angle wraps through 0.
  int starts = 0;
  for (size_t i = 0; i < out.samples.size(); ++i) {
    if (out.samples[i].start) {
      ++starts;
      CHECK(out.samples[i].angle_deg < 1.0);
      CHECK(out.samples[i - 1].angle_deg > 359.0);
    }
  }
  CHECK(starts == 1);
}

TEST_CASE("an express capsule with one flipped bit is rejected by its checksum") {
  const auto capsule = encodeExpressCapsule(10.0, false, distances(500), {});
  for (size_t byte = 0; byte < kCapsuleSize; ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      auto bad = capsule;
      bad[byte] ^= static_cast<uint8_t>(1 << bit);
      bool sync_ok = false;
      CHECK_FALSE(checkCapsule(bad.data(), &sync_ok));
    }
  }
  bool sync_ok = false;
  CHECK(checkCapsule(capsule.data(), &sync_ok));
}

TEST_CASE("express scan counts a corrupted capsule and keeps decoding the rest") {
  std::vector<uint8_t> bytes = encodeDescriptor(kCapsuleSize, true, kTypeExpressScan);
  std::vector<std::vector<uint8_t>> capsules;
  for (int c = 0; c < 6; ++c) capsules.push_back(encodeExpressCapsule(28.8 * c, c == 0, distances(100 * c), {}));
  capsules[4][30] ^= 0x04;
  for (const auto& c : capsules) append(bytes, c);
  ResponseDecoder decoder;
  decoder.expect(ResponseDecoder::Expect::kExpressScan);
  ResponseDecoder::Output out;
  decoder.feed(bytes.data(), bytes.size(), 0, &out);
  CHECK(decoder.stats().checksum_errors == 1);
  CHECK(decoder.stats().badFrames() == 1);
  CHECK(out.samples.size() == 3 * 32);  // capsules 0-2; 3 lost its successor, 5 has none yet
}

}  // namespace cairn::drivers::rplidar
