#include "estimates.h"

#include "log_runs.h"

namespace cairn::bench {

NamedTracks estimatesFor(const std::vector<FilterRun>& filters, const std::string& input_log,
                         const std::string& out_prefix) {
  NamedTracks estimates{{"wheel odometry", readWheelOdometryTrack(input_log, "ODOM_WHEEL")}};
  for (const FilterRun& f : filters) {
    const std::string out = out_prefix + f.name;
    run(binDir() + "/cairn-fusion --config " + f.config + " --offline " + input_log + " -o " + out + ".lcmlog",
        out + ".txt");
    estimates.emplace_back(f.name, readPoseTrack(out + ".lcmlog", "POSE_ODOM"));
  }
  return estimates;
}

}  // namespace cairn::bench
