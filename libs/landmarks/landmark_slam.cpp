#include "landmarks/landmark_slam.h"

#include <stdexcept>

#include "core/options_check.h"
#include "landmarks/ekf_slam.h"
#include "landmarks/fastslam.h"

namespace cairn::landmarks {

void UpdateSummary::add(const UpdateSummary& other) {
  observations += other.observations;
  associated += other.associated;
  created += other.created;
  ambiguous += other.ambiguous;
  pruned += other.pruned;
  agree += other.agree;
  disagree += other.disagree;
  duplicates += other.duplicates;
}

std::unique_ptr<LandmarkSlam> makeLandmarkSlam(const LandmarkSlamOptions& options, const Pose2& T_map_base) {
  options::check(options, "landmark slam options");  // options built in code are checked as a config is
  if (options.algorithm == "ekf") return std::make_unique<EkfSlam>(options, T_map_base);
  if (options.algorithm == "fastslam") return std::make_unique<FastSlam>(options, T_map_base);
  throw std::invalid_argument("landmark slam: unknown algorithm '" + options.algorithm + "' (ekf, fastslam)");
}

}  // namespace cairn::landmarks
