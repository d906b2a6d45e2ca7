#include "imu_emulator.h"

#include <cmath>

#include "cairn/imu_t.hpp"

namespace cairn::drivers {

using namespace witmotion;

void ImuEmulator::onImu(const sim::ImuSample& imu, Utime now) {
  if (!plugged()) return;
  const double* a = imu.linear_acceleration_mps2;
  const double* w = imu.angular_velocity_radps;
  if (last_utime_ != 0) yaw_rad_ += w[2] * utimeToSeconds(imu.utime - last_utime_);
  last_utime_ = imu.utime;
  const double roll = std::atan2(a[1], a[2]);
  const double pitch = std::atan2(-a[0], std::hypot(a[1], a[2]));
  const int16_t accel[4] = {accelToRaw(a[0]), accelToRaw(a[1]), accelToRaw(a[2]), 2500};
  const int16_t gyro[4] = {gyroToRaw(w[0]), gyroToRaw(w[1]), gyroToRaw(w[2]), 1200};
  const int16_t angle[4] = {angleToRaw(roll), angleToRaw(pitch), angleToRaw(yaw_rad_), 0x3412};
  send(encode(kAcceleration, accel));
  send(encode(kAngularRate, gyro));
  send(encode(kAngle, angle));

  cairn::imu_t msg{};
  msg.utime = now;
  msg.frame_id = "imu";
  msg.has_orientation = true;
  quaternionFromEuler(rawToAngle(angle[0]), rawToAngle(angle[1]), rawToAngle(angle[2]), msg.orientation_wxyz);
  for (int i = 0; i < 3; ++i) {
    msg.angular_velocity_radps[i] = rawToGyro(gyro[i]);
    msg.linear_acceleration_mps2[i] = rawToAccel(accel[i]);
  }
  bus_.publish("EMU_IMU", msg);
}

}  // namespace cairn::drivers
