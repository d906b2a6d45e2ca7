#include "speed_bench.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "fusion/fuser.h"
#include "fusion_messages.h"
#include "fusion_process_options.h"

namespace cairn::bench {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kSeconds = 30.0;
constexpr int kImuHz = 400, kOdomHz = 50;

// Synthetic messages of a robot driving a slow slalom.
cairn::imu_t imuAt(double t) {
  cairn::imu_t m{};
  m.utime = 1'000'000'000 + secondsToUtime(t);
  m.orientation_wxyz[0] = 1.0;
  m.angular_velocity_radps[2] = 0.3 * std::sin(0.5 * t);
  m.angular_velocity_covariance[8] = 4e-6;
  m.linear_acceleration_mps2[2] = 9.81;
  return m;
}

cairn::wheel_odometry_t odomAt(double t) {
  cairn::wheel_odometry_t m{};
  m.utime = 1'000'000'000 + secondsToUtime(t);
  m.vx_mps = 0.5;
  m.yaw_rate_radps = 0.3 * std::sin(0.5 * t);
  return m;
}

struct Timing {
  double imu_us = 0.0, odom_us = 0.0;
};

// Feeds the messages in time order to update(is_imu, t) and times each call.
template <class Update> Timing timeUpdates(Update update) {
  double imu_s = 0.0, odom_s = 0.0;
  int imu_n = 0, odom_n = 0;
  for (int k = 0; k < kSeconds * kImuHz; ++k) {
    const double t = static_cast<double>(k) / kImuHz;
    const bool odom_due = k % (kImuHz / kOdomHz) == 0;
    for (bool is_imu : {true, false}) {
      if (!is_imu && !odom_due) continue;
      const auto start = Clock::now();
      update(is_imu, t);
      const double s = std::chrono::duration<double>(Clock::now() - start).count();
      (is_imu ? imu_s : odom_s) += s;
      ++(is_imu ? imu_n : odom_n);
    }
  }
  return {1e6 * imu_s / imu_n, 1e6 * odom_s / odom_n};
}

// Conversion plus Euler integration of the twist: what any consumer of the inputs pays.
Timing baseline(const fusion::ImuConversion& imu_options) {
  double x = 0.0, y = 0.0, yaw = 0.0, vx = 0.0, last = 0.0;
  const Timing timing = timeUpdates([&](bool is_imu, double t) {
    if (is_imu) {
      const fusion::Observation o = fusion::fromMsg(imuAt(t), imu_options);
      yaw += o.z(fusion::kObsYawRate) * (t - last);
    } else {
      vx = fusion::fromMsg(odomAt(t)).z(fusion::kObsVx);
    }
    x += vx * std::cos(yaw) * (t - last);
    y += vx * std::sin(yaw) * (t - last);
    last = t;
  });
  if (!std::isfinite(x + y)) std::printf("baseline diverged\n");  // keeps the work observable
  return timing;
}

Timing filterTiming(fusion::FusionProcessOptions options, const std::string& type) {
  options.fusion.filter.type = type;
  fusion::Fuser fuser(options.fusion);
  return timeUpdates([&](bool is_imu, double t) {
    if (is_imu) {
      fuser.process(fusion::Input::kImu, fusion::fromMsg(imuAt(t), options.imu));
    } else {
      fuser.process(fusion::Input::kOdom, fusion::fromMsg(odomAt(t)));
    }
  });
}

}  // namespace

BenchPart speedBench(const std::string& fusion_config) {
  const auto options = options::loadFile<fusion::FusionProcessOptions>(fusion_config);
  std::vector<std::pair<std::string, Timing>> rows{{"baseline (convert + integrate)", baseline(options.imu)}};
  for (const char* type : {"ekf", "ukf", "aukf"}) rows.emplace_back(type, filterTiming(options, type));
  BenchPart part;
  std::ostringstream md;
  md << "Speed: " << kSeconds << " s of " << kImuHz << " Hz IMU + " << kOdomHz << " Hz odometry through Fuser::process "
     << "(conversion included), `" << fusion_config << "`, one thread\n\n"
     << "| filter | us per IMU update | us per odometry update | share of one core at 400 + 50 Hz |\n"
     << "|---|---|---|---|\n";
  for (const auto& [name, t] : rows) {
    const double core_share = (kImuHz * t.imu_us + kOdomHz * t.odom_us) * 1e-6;
    char row[200];
    std::snprintf(row, sizeof(row), "| %s | %.2f | %.2f | %.2f%% |\n", name.c_str(), t.imu_us, t.odom_us,
                  100.0 * core_share);
    md << row;
    part.json[name] = {{"imu_update_us", t.imu_us}, {"odom_update_us", t.odom_us}, {"core_share", core_share}};
  }
  part.markdown = md.str();
  return part;
}

}  // namespace cairn::bench
