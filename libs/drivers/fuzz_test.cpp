// Random bytes, random cuts and random bit flips into every decoder: nothing crashes,
// every byte is accounted for, and real frames that survive intact still decode.

#include <random>

#include "drivers/base_protocol.h"
#include "drivers/nmea.h"
#include "drivers/revolution_assembler.h"
#include "drivers/rplidar_protocol.h"
#include "drivers/test_bytes.h"
#include "drivers/witmotion.h"
#include "testing/catch.h"

namespace cairn::drivers {
namespace {

using testing::append;
using testing::randomBytes;

// Noise, interleaved with good frames, fed in random-sized chunks.
template <class Feed> void fuzz(uint32_t seed, const std::vector<uint8_t>& good, Feed feed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> chunk(1, 300), flips(0, 3), pick(0, 2);
  for (int round = 0; round < 200; ++round) {
    const int kind = pick(rng);
    std::vector<uint8_t> stream(kind == 0 ? randomBytes(rng, static_cast<size_t>(chunk(rng)) * 4) : good);
    if (kind == 2) {
      for (int f = flips(rng); f >= 0; --f) {
        stream[std::uniform_int_distribution<size_t>(0, stream.size() - 1)(rng)] ^=
            static_cast<uint8_t>(1 << std::uniform_int_distribution<int>(0, 7)(rng));
      }
      append(stream, randomBytes(rng, 17));
    }
    for (size_t i = 0; i < stream.size();) {
      const size_t n = std::min<size_t>(static_cast<size_t>(chunk(rng)), stream.size() - i);
      feed(&stream[i], n);
      i += n;
    }
  }
}

}  // namespace

TEST_CASE("fuzz: RPLIDAR responses in every mode") {
  using namespace rplidar;
  std::vector<uint8_t> good = encodeDescriptor(kCapsuleSize, true, kTypeExpressScan);
  for (int c = 0; c < 5; ++c) append(good, encodeExpressCapsule(30.0 * c, c == 0, {}, {}));
  append(good, encodeDescriptor(kNodeSize, true, kTypeScan));
  for (int i = 0; i < 30; ++i) append(good, encodeScanNode({i * 12.0, 500.0, 10, i == 0, 0}));
  append(good, encodeDescriptor(kInfoSize, false, kTypeInfo));
  append(good, encodeInfo({}));
  append(good, encodeDescriptor(kHealthSize, false, kTypeHealth));
  append(good, encodeHealth({}));
  for (auto mode : {ResponseDecoder::Expect::kScan, ResponseDecoder::Expect::kExpressScan,
                    ResponseDecoder::Expect::kInfo, ResponseDecoder::Expect::kHealth}) {
    ResponseDecoder decoder;
    RevolutionAssembler assembler(RevolutionOptions{}, 0.0);
    int64_t samples = 0;
    fuzz(static_cast<uint32_t>(mode) + 11, good, [&](const uint8_t* data, size_t n) {
      if (decoder.expecting() == ResponseDecoder::Expect::kNothing) decoder.expect(mode);
      ResponseDecoder::Output out;
      decoder.feed(data, n, 0, &out);
      for (const auto& s : out.samples) {
        CHECK(s.angle_deg >= 0.0);
        CHECK(s.angle_deg < 360.0);
        assembler.add(s);
        ++samples;
      }
    });
    CHECK(decoder.stats().frames > 0);
    CHECK(decoder.stats().badFrames() > 0);
  }
  RequestDecoder requests;
  std::vector<Request> out;
  fuzz(3, encodeMotorPwmRequest(500), [&](const uint8_t* data, size_t n) { requests.feed(data, n, &out); });
  CHECK(!out.empty());
}

TEST_CASE("fuzz: base frames") {
  std::vector<uint8_t> good = base::encode(base::Telemetry{});
  append(good, base::encode(base::SetPwm{1, 2, 3}));
  base::FrameDecoder decoder;
  std::vector<base::Frame> frames;
  fuzz(5, good, [&](const uint8_t* data, size_t n) { decoder.feed(data, n, 0, &frames); });
  CHECK(decoder.stats().frames > 100);
  CHECK(decoder.stats().badFrames() > 0);
}

TEST_CASE("fuzz: WitMotion frames") {
  const int16_t v[4] = {1, 2, 3, 4};
  std::vector<uint8_t> good = witmotion::encode(witmotion::kAcceleration, v);
  append(good, witmotion::encode(witmotion::kAngularRate, v));
  append(good, witmotion::encode(witmotion::kAngle, v));
  witmotion::FrameDecoder decoder;
  witmotion::ImuAssembler assembler;
  fuzz(7, good, [&](const uint8_t* data, size_t n) {
    std::vector<witmotion::Frame> frames;
    decoder.feed(data, n, 0, &frames);
    for (const auto& f : frames) assembler.add(f);
  });
  CHECK(decoder.stats().frames > 100);
  CHECK(decoder.stats().badFrames() > 0);
}

TEST_CASE("fuzz: NMEA sentences") {
  const std::string text = nmea::encodeGga("GP", nmea::Gga{1.0, 10.0, 20.0, 1, 7, 0.9, 100.0, 0.0}) +
                           nmea::encodeRmc("GP", nmea::Rmc{1.0, true, 10.0, 20.0, 0.5, 90.0});
  nmea::SentenceDecoder decoder;
  std::vector<nmea::Parsed> out;
  fuzz(9, std::vector<uint8_t>(text.begin(), text.end()),
       [&](const uint8_t* data, size_t n) { decoder.feed(data, n, 0, &out); });
  CHECK(decoder.stats().frames > 100);
  CHECK(decoder.stats().badFrames() > 0);
}

}  // namespace cairn::drivers
