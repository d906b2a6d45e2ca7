#pragma once

// The WitMotion standard serial protocol (WT901, JY901, HWT901B, WT61 ...): 11-byte
// frames 0x55, type, four int16 little-endian values, checksum = low byte of the sum of
// the first ten bytes. Types used here:
//   0x51 acceleration  ax ay az (value/32768 * 16 g), temperature (1/100 °C)
//   0x52 angular rate  wx wy wz (value/32768 * 2000 °/s), voltage (1/100 V)
//   0x53 angle         roll pitch yaw (value/32768 * 180°), version
//   0x59 quaternion    q0 q1 q2 q3 (value/32768)
// The sensor sends one group per output period in type order (0x51, 0x52, 0x53, ...); the
// assembler publishes one sample when the angle frame ends a group that had
// acceleration and angular rate. Host-to-sensor configuration commands are 5 bytes
// FF AA register low high (register 0x03 = output rate code, 0x0B = 200 Hz).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/time.h"
#include "drivers/decode_stats.h"

namespace cairn::drivers::witmotion {

constexpr uint8_t kHeader = 0x55;
constexpr size_t kFrameSize = 11;
constexpr uint8_t kAcceleration = 0x51;
constexpr uint8_t kAngularRate = 0x52;
constexpr uint8_t kAngle = 0x53;
constexpr uint8_t kQuaternion = 0x59;
constexpr double kGravity = 9.80665;
constexpr double kAccelRangeG = 16.0;
constexpr double kGyroRangeDps = 2000.0;

struct Frame {
  uint8_t type = 0;
  int16_t values[4] = {0, 0, 0, 0};
  Utime utime = 0;
};

std::vector<uint8_t> encode(uint8_t type, const int16_t values[4]);
// Physical values to raw counts (rounded, saturating).
int16_t accelToRaw(double mps2);
int16_t gyroToRaw(double radps);
int16_t angleToRaw(double rad);
double rawToAccel(int16_t raw);
double rawToGyro(int16_t raw);
double rawToAngle(int16_t raw);

class FrameDecoder {
 public:
  void feed(const uint8_t* data, size_t size, Utime utime, std::vector<Frame>* out);
  const DecodeStats& stats() const { return stats_; }

 private:
  std::vector<uint8_t> buffer_;
  std::vector<Utime> stamps_;
  DecodeStats stats_;
  GarbageCounter garbage_;
};

struct ImuSample {
  Utime utime = 0;  // reception of the group's first frame
  double angular_velocity_radps[3] = {0, 0, 0};
  double linear_acceleration_mps2[3] = {0, 0, 0};
  bool has_orientation = false;
  double orientation_wxyz[4] = {1, 0, 0, 0};
  double temperature_c = 0.0;
};

class ImuAssembler {
 public:
  std::optional<ImuSample> add(const Frame& frame);

 private:
  ImuSample sample_;
  bool have_accel_ = false, have_gyro_ = false;
  Utime group_start_ = 0;
};

// Quaternion (w, x, y, z) from roll, pitch, yaw (ZYX, radians).
void quaternionFromEuler(double roll, double pitch, double yaw, double wxyz[4]);

}  // namespace cairn::drivers::witmotion
