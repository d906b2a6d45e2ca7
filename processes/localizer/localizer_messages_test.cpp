#include <cmath>

#include "localizer_messages.h"
#include "testing/catch.h"

namespace cairn::localizer {
namespace {

TEST_CASE("the localized pose carries its covariance and the map->odom correction its frames") {
  localization::LocalizationEstimate e;
  e.utime = 42;
  e.T_map_base = Pose2(1.0, 2.0, 0.5);
  e.T_map_odom = Pose2(0.1, -0.2, 0.05);
  e.covariance << 0.04, 0.01, 0.0, 0.01, 0.09, 0.0, 0.0, 0.0, 0.0025;
  const auto pose = toPoseMsg(e);
  CHECK(pose.utime == 42);
  CHECK(pose.frame_id == "map");
  CHECK(pose.child_frame_id == "base_link");
  CHECK(pose.covariance[1] == 0.01);
  CHECK(pose.covariance[4] == 0.09);
  CHECK(pose.covariance[8] == 0.0025);
  const auto correction = toCorrectionMsg(e);
  CHECK(correction.child_frame_id == "odom");
  CHECK(correction.x_m == 0.1);
  localization::LocalizerStatus s;
  s.num_particles = 700;
  s.lost = true;
  s.last_problem = "scan has no valid beams";
  e.stale = true;
  const auto status = toStatusMsg(7, "amcl", "lost", s, e);
  CHECK(status.lost);
  CHECK(status.stale);
  CHECK(status.num_particles == 700);
  CHECK(status.problem == "scan has no valid beams");
  CHECK(status.yaw_std_rad == Approx(0.05));
  CHECK(status.position_std_m > 0.3);
  CHECK(status.position_std_m < 0.31);
}

TEST_CASE("an INITIAL_POSE without covariance takes the configured uncertainty") {
  cairn::pose2_stamped_t msg{};
  std::fill(std::begin(msg.covariance), std::end(msg.covariance), 0.0);
  CHECK(initialCovariance(msg, Eigen::Vector3d(0.5, 0.5, 0.2)).diagonal().isApprox(Eigen::Vector3d(0.25, 0.25, 0.04)));
  msg.covariance[0] = msg.covariance[4] = 0.01;
  msg.covariance[8] = 0.001;
  CHECK(initialCovariance(msg, Eigen::Vector3d(0.5, 0.5, 0.2))(0, 0) == 0.01);
}

}  // namespace
}  // namespace cairn::localizer
