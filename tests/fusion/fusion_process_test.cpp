// cairn-fusion as a process over a short simulated log: deterministic offline output,
// POSE_ODOM at the configured rate near the ground truth, status with statistics, and
// bad messages dropped and counted without a NaN in the output.

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "bus/log_file.h"
#include "cairn/fusion_status_t.hpp"
#include "cairn/imu_t.hpp"
#include "cairn/pose2_stamped_t.hpp"
#include "cairn/process_status_t.hpp"
#include "support/log_messages.h"
#include "support/process.h"
#include "testing/catch.h"
#include "testing/read_file.h"

namespace cairn {
namespace {

using namespace std::chrono_literals;

std::string tempPath(const std::string& name) { return testing::tempPath("fusion_test", name); }

int runChild(const std::vector<std::string>& argv) {
  return testing::runToEnd(argv, tempPath("children.txt"), 60s);
}

template <class Msg> std::vector<Msg> messages(const std::string& log, const std::string& channel) {
  return testing::logMessages<Msg>(log, channel);
}

// Copies a log, making every 10th IMU message NaN and every 25th go back 5 s in time.
void corrupt(const std::string& in, const std::string& out) {
  bus::LogReader reader(in);
  bus::LogWriter writer(out);
  int n = 0;
  while (auto event = reader.next()) {
    cairn::imu_t imu;
    if (event->channel == "IMU" && imu.decode(event->data.data(), 0, static_cast<int>(event->data.size())) > 0) {
      ++n;
      if (n % 10 == 0) imu.angular_velocity_radps[2] = NAN;
      if (n % 25 == 0) imu.utime -= 5'000'000;
      imu.encode(event->data.data(), 0, static_cast<int>(event->data.size()));
    }
    writer.write(event->utime, event->channel, event->data.data(), event->data.size());
  }
}

std::string fusion() { return testing::binDir() + "/cairn-fusion"; }

}  // namespace

TEST_CASE("cairn-fusion offline follows the simulated robot, deterministically") {
  const std::string sim = tempPath("sim.lcmlog"), a = tempPath("a.lcmlog"), b = tempPath("b.lcmlog");
  REQUIRE(runChild({testing::binDir() + "/cairn-sim", "--config", "configs/sim.yaml", "--duration", "20", "-o", sim}) == 0);
  REQUIRE(runChild({fusion(), "--config", "configs/fusion/ukf.yaml", "--offline", sim, "-o", a}) == 0);
  REQUIRE(runChild({fusion(), "--config", "configs/fusion/ukf.yaml", "--offline", sim, "-o", b}) == 0);
  CHECK(cairn::testing::readFileBytes(a) == cairn::testing::readFileBytes(b));

  const auto poses = messages<cairn::pose2_stamped_t>(a, "POSE_ODOM");
  CHECK(poses.size() == Approx(20 * 50).epsilon(0.02));
  const auto truth = messages<cairn::pose2_stamped_t>(sim, "GROUND_TRUTH");
  REQUIRE(!poses.empty());
  REQUIRE(!truth.empty());
  // The odom frame starts at the first truth pose (5, 5, 0) of configs/sim.yaml.
  const double dx = poses.back().x_m + 5.0 - truth.back().x_m, dy = poses.back().y_m + 5.0 - truth.back().y_m;
  CHECK(std::hypot(dx, dy) < 0.1);

  const auto status = messages<cairn::fusion_status_t>(a, "FUSION_STATUS");
  REQUIRE(!status.empty());
  const auto& last = status.back();
  CHECK(last.filter == "ukf");
  CHECK(last.resets == 0);
  REQUIRE(last.num_inputs == 4);
  CHECK(last.inputs[0].input == "odom");
  CHECK(last.inputs[0].fused > 900);
  CHECK(last.inputs[1].fused > 3900);
  CHECK(last.inputs[1].mean_nis_per_dof > 0.1);
  CHECK(last.inputs[1].mean_nis_per_dof < 10.0);
  for (const std::string& path : {sim, a, b}) std::filesystem::remove(path);
}

TEST_CASE("cairn-fusion drops NaN and stale IMU messages, counts them, and never publishes NaN") {
  const std::string sim = tempPath("sim2.lcmlog"), bad = tempPath("bad.lcmlog"), out = tempPath("out.lcmlog");
  REQUIRE(runChild({testing::binDir() + "/cairn-sim", "--config", "configs/sim.yaml", "--duration", "10", "-o", sim}) == 0);
  corrupt(sim, bad);
  REQUIRE(runChild({fusion(), "--config", "configs/fusion/aukf.yaml", "--offline", bad, "-o", out}) == 0);
  for (const auto& pose : messages<cairn::pose2_stamped_t>(out, "POSE_ODOM")) {
    REQUIRE(std::isfinite(pose.x_m + pose.y_m + pose.yaw_rad));
    for (double c : pose.covariance) REQUIRE(std::isfinite(c));
  }
  const auto status = messages<cairn::fusion_status_t>(out, "FUSION_STATUS");
  REQUIRE(!status.empty());
  const auto& imu = status.back().inputs[1];
  // 1999 IMU messages: every 10th NaN (199), every 25th 5 s stale (79, of which those
  // also NaN, every 50th, count as NaN: 39). The bus drops the NaN ones before fusion
  // sees them (counted in STATUS_FUSION); fusion drops the stale ones.
  CHECK(imu.rejected_invalid == 0);
  CHECK(imu.dropped_late == 79 - 39);
  CHECK(status.back().resets == 0);
  const auto heartbeats = messages<cairn::process_status_t>(out, "STATUS_FUSION");
  REQUIRE(!heartbeats.empty());
  bool counted = false;
  for (const auto& ch : heartbeats.back().channels) {
    if (ch.channel == "IMU") counted = ch.rejected_non_finite == 199 && ch.dropped == 40 && ch.last_problem.size() > 0;
  }
  CHECK(counted);
  for (const std::string& path : {sim, bad, out}) std::filesystem::remove(path);
}

TEST_CASE("cairn-fusion with GPS fixes holds a drifting odometry to the simulated truth") {
  // 1 % larger right wheel: wheel odometry and the gyro-aided estimate drift for metres.
  const std::string sim = tempPath("gps_sim.lcmlog"), with = tempPath("gps.lcmlog"), without = tempPath("nogps.lcmlog");
  REQUIRE(runChild({testing::binDir() + "/cairn-sim", "--config", "tests/fusion/sim_gps.yaml", "--duration", "120", "-o", sim}) == 0);
  REQUIRE(runChild({fusion(), "--config", "tests/fusion/fusion_gps.yaml", "--offline", sim, "-o", with}) == 0);
  REQUIRE(runChild({fusion(), "--config", "configs/fusion.yaml", "--offline", sim, "-o", without}) == 0);
  const auto truth = messages<cairn::pose2_stamped_t>(sim, "GROUND_TRUTH");
  REQUIRE(!truth.empty());
  // Largest distance to the truth over the run; the odom frame starts at the truth's (5, 5, 0).
  const auto worst = [&truth](const std::string& log) {
    const auto poses = messages<cairn::pose2_stamped_t>(log, "POSE_ODOM");
    REQUIRE(poses.size() > 1000);
    double worst_m = 0.0;
    size_t k = 0;
    for (const auto& p : poses) {
      while (k + 1 < truth.size() && truth[k + 1].utime <= p.utime) ++k;
      const double e = std::hypot(p.x_m + 5.0 - truth[k].x_m, p.y_m + 5.0 - truth[k].y_m);
      worst_m = std::max(worst_m, e);
    }
    return worst_m;
  };
  const double with_gps = worst(with), without_gps = worst(without);
  INFO("worst position error with GPS " << with_gps << " m, without " << without_gps << " m");
  CHECK(without_gps > 2.0);
  CHECK(with_gps < 0.1 * without_gps);
  CHECK(with_gps < 2.0);  // 1 m GPS noise
  const auto status = messages<cairn::fusion_status_t>(with, "FUSION_STATUS");
  REQUIRE(!status.empty());
  CHECK(status.back().inputs[2].input == "gps");
  // 2.5 Hz for 120 s: 300 fixes, the first 10 place the datum, a few are gated.
  CHECK(status.back().inputs[2].fused > 250);
  CHECK(status.back().inputs[2].mean_nis_per_dof < 3.0);
  for (const std::string& path : {sim, with, without}) std::filesystem::remove(path);
}

}  // namespace cairn
