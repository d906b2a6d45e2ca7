#include "drivers/witmotion.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"
#include "drivers/byte_io.h"

namespace cairn::drivers::witmotion {
namespace {

int16_t toRaw(double value, double full_scale) {
  return static_cast<int16_t>(std::clamp<long>(std::lround(value / full_scale * 32768.0), -32768, 32767));
}

uint8_t sumOf(const uint8_t* data, size_t size) {
  unsigned sum = 0;
  for (size_t i = 0; i < size; ++i) sum += data[i];
  return static_cast<uint8_t>(sum & 0xFF);
}

}  // namespace

std::vector<uint8_t> encode(uint8_t type, const int16_t values[4]) {
  std::vector<uint8_t> out{kHeader, type};
  for (int i = 0; i < 4; ++i) putI16(out, values[i]);
  out.push_back(sumOf(out.data(), 10));
  return out;
}

int16_t accelToRaw(double mps2) { return toRaw(mps2, kAccelRangeG * kGravity); }
int16_t gyroToRaw(double radps) { return toRaw(radToDeg(radps), kGyroRangeDps); }
int16_t angleToRaw(double rad) { return toRaw(radToDeg(wrapAngle(rad)), 180.0); }
double rawToAccel(int16_t raw) { return raw / 32768.0 * kAccelRangeG * kGravity; }
double rawToGyro(int16_t raw) { return degToRad(raw / 32768.0 * kGyroRangeDps); }
double rawToAngle(int16_t raw) { return degToRad(raw / 32768.0 * 180.0); }

void FrameDecoder::feed(const uint8_t* data, size_t size, Utime utime, std::vector<Frame>* out) {
  buffer_.insert(buffer_.end(), data, data + size);
  stamps_.insert(stamps_.end(), size, utime);
  size_t pos = 0;
  while (buffer_.size() - pos >= 2) {
    const uint8_t type = buffer_[pos + 1];
    const bool known = type >= 0x50 && type <= 0x5A;
    if (buffer_[pos] != kHeader || !known) {
      garbage_.skip(stats_);
      ++pos;
      continue;
    }
    if (buffer_.size() - pos < kFrameSize) break;
    if (sumOf(&buffer_[pos], 10) != buffer_[pos + 10]) {
      ++stats_.checksum_errors;
      garbage_.absorb();
      ++pos;
      continue;
    }
    Frame frame;
    frame.type = type;
    for (int i = 0; i < 4; ++i) frame.values[i] = getI16(&buffer_[pos + 2 + 2 * i]);
    frame.utime = stamps_[pos];
    out->push_back(frame);
    ++stats_.frames;
    garbage_.good();
    pos += kFrameSize;
  }
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<long>(pos));
  stamps_.erase(stamps_.begin(), stamps_.begin() + static_cast<long>(pos));
}

void quaternionFromEuler(double roll, double pitch, double yaw, double wxyz[4]) {
  const double cr = std::cos(roll / 2), sr = std::sin(roll / 2);
  const double cp = std::cos(pitch / 2), sp = std::sin(pitch / 2);
  const double cy = std::cos(yaw / 2), sy = std::sin(yaw / 2);
  wxyz[0] = cr * cp * cy + sr * sp * sy;
  wxyz[1] = sr * cp * cy - cr * sp * sy;
  wxyz[2] = cr * sp * cy + sr * cp * sy;
  wxyz[3] = cr * cp * sy - sr * sp * cy;
}

std::optional<ImuSample> ImuAssembler::add(const Frame& frame) {
  switch (frame.type) {
    case kAcceleration:
      // The first frame of a group: anything half-assembled before it is stale.
      sample_ = ImuSample();
      have_gyro_ = false;
      group_start_ = frame.utime;
      for (int i = 0; i < 3; ++i) sample_.linear_acceleration_mps2[i] = rawToAccel(frame.values[i]);
      sample_.temperature_c = frame.values[3] / 100.0;
      have_accel_ = true;
      return std::nullopt;
    case kAngularRate:
      for (int i = 0; i < 3; ++i) sample_.angular_velocity_radps[i] = rawToGyro(frame.values[i]);
      have_gyro_ = true;
      return std::nullopt;
    case kQuaternion:
      for (int i = 0; i < 4; ++i) sample_.orientation_wxyz[i] = frame.values[i] / 32768.0;
      sample_.has_orientation = true;
      return std::nullopt;
    case kAngle: {
      if (!have_accel_ || !have_gyro_) return std::nullopt;
      if (!sample_.has_orientation) {
        quaternionFromEuler(rawToAngle(frame.values[0]), rawToAngle(frame.values[1]), rawToAngle(frame.values[2]),
                            sample_.orientation_wxyz);
        sample_.has_orientation = true;
      }
      sample_.utime = group_start_;
      have_accel_ = have_gyro_ = false;
      return sample_;
    }
    default: return std::nullopt;
  }
}

}  // namespace cairn::drivers::witmotion
