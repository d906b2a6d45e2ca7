#include "husky_bench.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "estimates.h"
#include "log_runs.h"
#include "tracks.h"

namespace cairn::bench {
namespace {

// robot_localization's regression targets for this bag (data README section 5).
struct Target {
  const char* name;
  double x, y;
};
const Target kTargets[] = {{"robot_localization EKF", -40.0454, -76.9988}, {"robot_localization UKF", -39.7333, -76.9820}};
const std::vector<FilterRun> kFilters = {{"EKF", "configs/fusion/husky.yaml"},
                                        {"UKF", "configs/fusion/husky_ukf.yaml"},
                                        {"AUKF", "configs/fusion/husky_aukf.yaml"},
                                        {"EKF-gyro", "configs/fusion/husky_gyro.yaml"}};

}  // namespace

std::optional<BenchPart> huskyBench(const std::string& out_dir, const std::string& bag, std::string* reason) {
  const std::string importer = binDir() + "/cairn-import", log = out_dir + "/fusion_husky.lcmlog";
  if (!std::filesystem::exists(importer)) {
    *reason = "cairn-import is not built";
    return std::nullopt;
  }
  if (!std::filesystem::exists(bag)) {
    *reason = bag + " is missing";
    return std::nullopt;
  }
  try {
    run(importer + " " + bag + " -o " + log, out_dir + "/fusion_husky_import.txt");
  } catch (const std::runtime_error& e) {
    *reason = e.what();
    return std::nullopt;
  }
  const Track gps = readGpsTrack(log, "GPS");
  const NamedTracks estimates = estimatesFor(kFilters, log, out_dir + "/fusion_husky_");
  BenchPart part;
  std::ostringstream md;
  md << "Husky `test1.bag` (IMU + wheel odometry fused as in robot_localization's test, IMU mount applied; "
        "EKF-gyro: the gyro's yaw rate instead of the IMU's absolute yaw; GPS only as reference, "
     << gps.size() << " fixes)\n\n"
     << "| estimate | final x m | final y m | to r_l EKF m | to r_l UKF m | path RMSE vs GPS m (aligned) |\n"
     << "|---|---|---|---|---|---|\n";
  for (const auto& [name, track] : estimates) {
    if (track.empty()) continue;
    const Pose2& last = track.back().pose;
    const double to_ekf = std::hypot(last.x() - kTargets[0].x, last.y() - kTargets[0].y);
    const double to_ukf = std::hypot(last.x() - kTargets[1].x, last.y() - kTargets[1].y);
    const double gps_rmse = alignedPositionRmse(track, gps);
    char row[256];
    std::snprintf(row, sizeof(row), "| %s | %.3f | %.3f | %.3f | %.3f | %.3f |\n", name.c_str(), last.x(), last.y(),
                  to_ekf, to_ukf, gps_rmse);
    md << row;
    part.json[name] = {{"final_x_m", last.x()}, {"final_y_m", last.y()}, {"distance_to_rl_ekf_m", to_ekf},
                       {"distance_to_rl_ukf_m", to_ukf}, {"gps_path_rmse_m", gps_rmse}};
  }
  for (const Target& t : kTargets) md << "| " << t.name << " (target) | " << t.x << " | " << t.y << " | | | |\n";
  part.markdown = md.str();
  return part;
}

}  // namespace cairn::bench
