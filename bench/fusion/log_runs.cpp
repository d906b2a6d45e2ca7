#include "log_runs.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <random>
#include <stdexcept>

#include "bus/log_file.h"
#include "cairn/imu_t.hpp"

namespace cairn::bench {

std::string binDir() { return std::filesystem::read_symlink("/proc/self/exe").parent_path().string(); }

void run(const std::string& command, const std::string& log_path) {
  const std::string full = command + " >" + log_path + " 2>&1";
  if (std::system(full.c_str()) != 0) throw std::runtime_error("failed: " + command + " (see " + log_path + ")");
}

void addImuVibration(const std::string& in, const std::string& out, double t0_s, double t1_s, double gyro_sigma_radps,
                     double accel_sigma_mps2, uint32_t seed) {
  bus::LogReader reader(in);
  bus::LogWriter writer(out);
  std::mt19937 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  Utime first = -1;
  while (auto event = reader.next()) {
    if (first < 0) first = event->utime;
    const double t = utimeToSeconds(event->utime - first);
    cairn::imu_t imu;
    if (event->channel == "IMU" && t >= t0_s && t <= t1_s &&
        imu.decode(event->data.data(), 0, static_cast<int>(event->data.size())) > 0) {
      for (double& w : imu.angular_velocity_radps) w += gyro_sigma_radps * unit(rng);
      for (double& a : imu.linear_acceleration_mps2) a += accel_sigma_mps2 * unit(rng);
      event->data.resize(static_cast<size_t>(imu.getEncodedSize()));
      imu.encode(event->data.data(), 0, static_cast<int>(event->data.size()));
    }
    writer.write(event->utime, event->channel, event->data.data(), event->data.size());
  }
}

}  // namespace cairn::bench
