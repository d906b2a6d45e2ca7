#include "drivers/rplidar_protocol.h"

#include <algorithm>
#include <cmath>

#include "drivers/byte_io.h"

namespace cairn::drivers::rplidar {
namespace {

uint8_t xorOf(const uint8_t* data, size_t size) {
  uint8_t sum = 0;
  for (size_t i = 0; i < size; ++i) sum ^= data[i];
  return sum;
}

uint8_t descriptorTypeFor(ResponseDecoder::Expect expect) {
  switch (expect) {
    case ResponseDecoder::Expect::kInfo: return kTypeInfo;
    case ResponseDecoder::Expect::kHealth: return kTypeHealth;
    case ResponseDecoder::Expect::kScan: return kTypeScan;
    case ResponseDecoder::Expect::kExpressScan: return kTypeExpressScan;
    default: return 0;
  }
}

double wrap360(double deg) {
  deg = std::fmod(deg, 360.0);
  return deg < 0 ? deg + 360.0 : deg;
}

}  // namespace

std::vector<uint8_t> encodeRequest(uint8_t command, const std::vector<uint8_t>& payload) {
  std::vector<uint8_t> out{kSyncByte, command};
  if (command & 0x80) {
    out.push_back(static_cast<uint8_t>(payload.size()));
    out.insert(out.end(), payload.begin(), payload.end());
    out.push_back(xorOf(out.data(), out.size()));
  }
  return out;
}

std::vector<uint8_t> encodeExpressScanRequest() { return encodeRequest(kCmdExpressScan, {0, 0, 0, 0, 0}); }

std::vector<uint8_t> encodeMotorPwmRequest(uint16_t pwm) {
  std::vector<uint8_t> payload;
  putU16(payload, pwm);
  return encodeRequest(kCmdSetMotorPwm, payload);
}

std::vector<uint8_t> encodeDescriptor(uint32_t length, bool multiple, uint8_t type) {
  std::vector<uint8_t> out{kSyncByte, kSyncByte2};
  putU32(out, (length & 0x3FFFFFFF) | (multiple ? (1u << 30) : 0u));
  out.push_back(type);
  return out;
}

std::vector<uint8_t> encodeInfo(const DeviceInfo& info) {
  std::vector<uint8_t> out;
  out.reserve(kInfoSize);
  for (uint8_t b : {info.model, info.firmware_minor, info.firmware_major, info.hardware}) out.push_back(b);
  for (uint8_t b : info.serial) out.push_back(b);
  return out;
}

std::vector<uint8_t> encodeHealth(const Health& health) {
  std::vector<uint8_t> out{health.status};
  putU16(out, health.error_code);
  return out;
}

std::vector<uint8_t> encodeScanNode(const Sample& sample) {
  const auto angle_q6 = static_cast<uint16_t>(std::lround(wrap360(sample.angle_deg) * 64.0) % (360 * 64));
  const auto distance_q2 = static_cast<uint16_t>(std::clamp<long>(std::lround(sample.distance_mm * 4.0), 0, 65535));
  std::vector<uint8_t> out;
  out.push_back(static_cast<uint8_t>((std::min<uint8_t>(sample.quality, 63) << 2) | (sample.start ? 0x01 : 0x02)));
  out.push_back(static_cast<uint8_t>(((angle_q6 & 0x7F) << 1) | 0x01));
  out.push_back(static_cast<uint8_t>(angle_q6 >> 7));
  putU16(out, distance_q2);
  return out;
}

std::vector<uint8_t> encodeExpressCapsule(double start_angle_deg, bool start, const std::array<uint16_t, 32>& distances_mm,
                                          const std::array<uint8_t, 32>& offsets_q3) {
  std::vector<uint8_t> out{0xA0, 0x50};
  const auto angle_q6 = static_cast<uint16_t>(std::lround(wrap360(start_angle_deg) * 64.0) % (360 * 64));
  putU16(out, static_cast<uint16_t>(angle_q6 | (start ? 0x8000 : 0)));
  for (int cabin = 0; cabin < 16; ++cabin) {
    const int a = 2 * cabin, b = 2 * cabin + 1;
    const uint8_t da = offsets_q3[a] & 0x3F, db = offsets_q3[b] & 0x3F;
    putU16(out, static_cast<uint16_t>((std::min<uint16_t>(distances_mm[a], 16383) << 2) | (da >> 4)));
    putU16(out, static_cast<uint16_t>((std::min<uint16_t>(distances_mm[b], 16383) << 2) | (db >> 4)));
    out.push_back(static_cast<uint8_t>((da & 0x0F) | ((db & 0x0F) << 4)));
  }
  const uint8_t sum = xorOf(out.data() + 2, kCapsuleSize - 2);
  out[0] = static_cast<uint8_t>(0xA0 | (sum & 0x0F));
  out[1] = static_cast<uint8_t>(0x50 | (sum >> 4));
  return out;
}

bool checkCapsule(const uint8_t* capsule, bool* sync_ok) {
  *sync_ok = (capsule[0] >> 4) == 0xA && (capsule[1] >> 4) == 0x5;
  if (!*sync_ok) return false;
  const uint8_t sum = static_cast<uint8_t>((capsule[0] & 0x0F) | ((capsule[1] & 0x0F) << 4));
  return sum == xorOf(capsule + 2, kCapsuleSize - 2);
}

// ---------------------------------------------------------------------------------
void ResponseDecoder::expect(Expect what) {
  expect_ = what;
  in_payload_ = false;
  previous_capsule_.reset();
  previous_express_angle_ = -1.0;
}

void ResponseDecoder::skipByte() {
  garbage_.skip(stats_);
  buffer_.erase(buffer_.begin());
  stamps_.erase(stamps_.begin());
}

void ResponseDecoder::feed(const uint8_t* data, size_t size, Utime utime, Output* out) {
  buffer_.insert(buffer_.end(), data, data + size);
  stamps_.insert(stamps_.end(), size, utime);
  while (!buffer_.empty() && parseOne(out)) {
  }
  // Nothing sane is ever this long: a stream of noise must not grow without bound.
  if (buffer_.size() > 8192) {
    while (buffer_.size() > kCapsuleSize) skipByte();
  }
}

bool ResponseDecoder::parseOne(Output* out) {
  if (expect_ == Expect::kNothing) {
    skipByte();
    return true;
  }
  if (!in_payload_) return parseDescriptor();
  switch (expect_) {
    case Expect::kScan: return parseNode(out);
    case Expect::kExpressScan: return parseCapsule(out);
    case Expect::kInfo:
      if (buffer_.size() < kInfoSize) return false;
      {
        DeviceInfo info;
        info.model = buffer_[0];
        info.firmware_minor = buffer_[1];
        info.firmware_major = buffer_[2];
        info.hardware = buffer_[3];
        std::copy(buffer_.begin() + 4, buffer_.begin() + 20, info.serial.begin());
        out->info = info;
      }
      break;
    case Expect::kHealth:
      if (buffer_.size() < kHealthSize) return false;
      out->health = Health{buffer_[0], getU16(&buffer_[1])};
      break;
    default: break;
  }
  const size_t n = expect_ == Expect::kInfo ? kInfoSize : kHealthSize;
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<long>(n));
  stamps_.erase(stamps_.begin(), stamps_.begin() + static_cast<long>(n));
  ++stats_.frames;
  garbage_.good();
  expect_ = Expect::kNothing;
  in_payload_ = false;
  return true;
}

bool ResponseDecoder::parseDescriptor() {
  if (buffer_[0] != kSyncByte) {
    skipByte();
    return true;
  }
  if (buffer_.size() < 7) return false;
  const uint32_t length_mode = getU32(&buffer_[2]);
  const uint32_t length = length_mode & 0x3FFFFFFF;
  const uint8_t type = buffer_[6];
  const bool scan = expect_ == Expect::kScan || expect_ == Expect::kExpressScan;
  const uint32_t want_length = expect_ == Expect::kScan          ? kNodeSize
                               : expect_ == Expect::kExpressScan ? kCapsuleSize
                               : expect_ == Expect::kInfo        ? kInfoSize
                                                                 : kHealthSize;
  if (buffer_[1] != kSyncByte2 || type != descriptorTypeFor(expect_) || length != want_length ||
      ((length_mode >> 30) == 1) != scan) {
    skipByte();
    return true;
  }
  buffer_.erase(buffer_.begin(), buffer_.begin() + 7);
  stamps_.erase(stamps_.begin(), stamps_.begin() + 7);
  garbage_.good();
  in_payload_ = true;
  return true;
}

bool ResponseDecoder::parseNode(Output* out) {
  if (buffer_.size() < kNodeSize) return false;
  const uint8_t* p = buffer_.data();
  const bool s = p[0] & 0x01, not_s = (p[0] >> 1) & 0x01, c = p[1] & 0x01;
  const uint16_t angle_q6 = static_cast<uint16_t>((p[1] >> 1) | (p[2] << 7));
  if (s == not_s || !c || angle_q6 >= 360 * 64) {
    skipByte();
    return true;
  }
  Sample sample;
  sample.quality = static_cast<uint8_t>(p[0] >> 2);
  sample.start = s;
  sample.angle_deg = angle_q6 / 64.0;
  sample.distance_mm = getU16(p + 3) / 4.0;
  sample.utime = stamps_[0];
  out->samples.push_back(sample);
  buffer_.erase(buffer_.begin(), buffer_.begin() + kNodeSize);
  stamps_.erase(stamps_.begin(), stamps_.begin() + kNodeSize);
  ++stats_.frames;
  garbage_.good();
  return true;
}

bool ResponseDecoder::parseCapsule(Output* out) {
  if (buffer_.size() < 2) return false;
  if ((buffer_[0] >> 4) != 0xA || (buffer_[1] >> 4) != 0x5) {
    skipByte();
    return true;
  }
  if (buffer_.size() < kCapsuleSize) return false;
  bool sync_ok = false;
  if (!checkCapsule(buffer_.data(), &sync_ok)) {
    ++stats_.checksum_errors;
    buffer_.erase(buffer_.begin());
    stamps_.erase(stamps_.begin());
    garbage_.absorb();  // the bytes skipped next belong to the counted capsule
    previous_capsule_.reset();  // the angle step across a lost capsule is unknown
    return true;
  }
  const uint8_t* p = buffer_.data();
  Capsule capsule;
  const uint16_t start = getU16(p + 2);
  capsule.start_angle_deg = (start & 0x7FFF) / 64.0;
  capsule.start = start & 0x8000;
  capsule.utime = stamps_[0];
  for (int cabin = 0; cabin < 16; ++cabin) {
    const uint8_t* q = p + 4 + 5 * cabin;
    const uint16_t d1 = getU16(q), d2 = getU16(q + 2);
    capsule.distances_mm[2 * cabin] = d1 >> 2;
    capsule.distances_mm[2 * cabin + 1] = d2 >> 2;
    capsule.offsets_q3[2 * cabin] = static_cast<uint8_t>((q[4] & 0x0F) | ((d1 & 0x3) << 4));
    capsule.offsets_q3[2 * cabin + 1] = static_cast<uint8_t>((q[4] >> 4) | ((d2 & 0x3) << 4));
  }
  buffer_.erase(buffer_.begin(), buffer_.begin() + kCapsuleSize);
  stamps_.erase(stamps_.begin(), stamps_.begin() + kCapsuleSize);
  ++stats_.frames;
  garbage_.good();
  if (capsule.start) previous_capsule_.reset();
  if (previous_capsule_) emitCapsule(*previous_capsule_, capsule.start_angle_deg, out);
  previous_capsule_ = capsule;
  return true;
}

void ResponseDecoder::emitCapsule(const Capsule& capsule, double next_start_deg, Output* out) {
  double diff = next_start_deg - capsule.start_angle_deg;
  if (diff < 0) diff += 360.0;
  for (int k = 0; k < kCapsuleSamples; ++k) {
    Sample sample;
    sample.angle_deg = wrap360(capsule.start_angle_deg + diff * k / kCapsuleSamples - capsule.offsets_q3[k] / 8.0);
    sample.distance_mm = capsule.distances_mm[k];
    // Express capsules carry no per-sample start flag: a revolution starts where the
    // angle wraps through zero, as in Slamtec's SDK.
    sample.start = previous_express_angle_ >= 0 && sample.angle_deg < previous_express_angle_ - 180.0;
    previous_express_angle_ = sample.angle_deg;
    sample.utime = capsule.utime;
    out->samples.push_back(sample);
  }
}

// ---------------------------------------------------------------------------------
void RequestDecoder::feed(const uint8_t* data, size_t size, std::vector<Request>* out) {
  buffer_.insert(buffer_.end(), data, data + size);
  while (!buffer_.empty()) {
    if (buffer_[0] != kSyncByte) {
      garbage_.skip(stats_);
      buffer_.erase(buffer_.begin());
      continue;
    }
    if (buffer_.size() < 2) return;
    const uint8_t command = buffer_[1];
    size_t length = 2;
    if (command & 0x80) {
      if (buffer_.size() < 3) return;
      length = 4 + buffer_[2];
      if (buffer_.size() < length) return;
      if (xorOf(buffer_.data(), length - 1) != buffer_[length - 1]) {
        ++stats_.checksum_errors;
        buffer_.erase(buffer_.begin());
        continue;
      }
    }
    Request request;
    request.command = command;
    if (command & 0x80) request.payload.assign(buffer_.begin() + 3, buffer_.begin() + static_cast<long>(length) - 1);
    out->push_back(std::move(request));
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<long>(length));
    ++stats_.frames;
    garbage_.good();
  }
}

}  // namespace cairn::drivers::rplidar
