#pragma once

// Running the cairn executables for the bench, and the one effect the simulator
// cannot make yet: a period of high vibration on the IMU.

#include <cstdint>
#include <string>

namespace cairn::bench {

// The folder of this executable (where cairn-sim, cairn-fusion and cairn-import are).
std::string binDir();
// Runs a shell command with its output to log_path; throws std::runtime_error when it fails.
void run(const std::string& command, const std::string& log_path);

// Copies a log, adding zero-mean Gaussian noise to the gyro and accelerometers of IMU
// messages between t0_s and t1_s after the first event. The messages' declared
// covariances stay as they were: the driver does not know the robot shakes.
void addImuVibration(const std::string& in, const std::string& out, double t0_s, double t1_s, double gyro_sigma_radps,
                     double accel_sigma_mps2, uint32_t seed);

}  // namespace cairn::bench
