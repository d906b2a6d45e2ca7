// cairn-trajectory: one pose channel of an LCM log -> a TUM trajectory file.
//
//   cairn-trajectory run.lcmlog --channel POSE_MAP -o traj.tum
//   cairn-trajectory intel.lcmlog --channel ODOM_WHEEL --at LIDAR_SCAN -o odom_at_scans.tum
//
// With --at, the poses are taken at the stamps of another channel (nearest pose, or
// interpolated, never further than --tolerance away).

#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "eval/trajectory_lookup.h"
#include "io/tum.h"
#include "pose_log.h"

int main(int argc, char** argv) {
  CLI::App app{"cairn-trajectory: export a pose channel of an LCM log to TUM", "cairn-trajectory"};
  std::string input, channel, at_channel, output, lookup_name = "nearest";
  double tolerance_s = 1.0;
  app.add_option("log", input, "LCM log")->required()->check(CLI::ExistingFile);
  app.add_option("--channel", channel, "pose channel (pose2_stamped_t or wheel_odometry_t)")->required();
  app.add_option("-o,--output", output, "TUM file to write")->required();
  app.add_option("--at", at_channel, "take the poses at the message stamps of this channel");
  app.add_option("--lookup", lookup_name, "with --at: nearest or interpolate")
      ->check(CLI::IsMember({"nearest", "interpolate"}));
  app.add_option("--tolerance", tolerance_s, "with --at: largest gap (s) between a stamp and a pose used for it")
      ->check(CLI::NonNegativeNumber);
  CLI11_PARSE(app, argc, argv);
  spdlog::set_default_logger(spdlog::stderr_color_st("stderr"));  // stdout carries the results

  try {
    const auto log = cairn::trajectory::readPoseLog(input, channel, at_channel);
    for (const auto& [reason, n] : log.skips.byReason()) spdlog::warn("{}: skipped {} ({})", input, n, reason);
    for (const auto& example : log.skips.examples()) spdlog::warn("{}", example);
    if (log.poses.empty()) {
      spdlog::error("{}: no pose on channel {}", input, channel);
      return 1;
    }
    cairn::io::Trajectory trajectory = log.poses;
    if (!at_channel.empty()) {
      const cairn::eval::LookupOptions lookup{*cairn::eval::lookupFromName(lookup_name),
                                              cairn::secondsToUtime(tolerance_s)};
      size_t missing = 0;
      trajectory = cairn::eval::sampleAt(log.poses, log.at_stamps, lookup, &missing);
      spdlog::info("{} stamps on {}: {} poses ({} within {} s), {} without a pose", log.at_stamps.size(), at_channel,
                   trajectory.size(), lookup_name, tolerance_s, missing);
    }
    cairn::io::writeTum(output, trajectory);
    spdlog::info("wrote {} poses of {} ({}) to {}", trajectory.size(), channel, log.pose_type, output);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return 0;
}
