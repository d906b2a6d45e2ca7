#include "localization/testing_map.h"

#include <cmath>
#include <limits>

#include "core/angles.h"
#include "localization/beam_model.h"

namespace cairn::localization::testing {

LocalizationMap makeRoom() {
  LocalizationMap map;
  map.resolution_m = 0.05;
  map.width = 260;  // 13 m: one metre of unknown margin around the 12 x 9 m room
  map.height = 200;
  map.origin_x_m = -0.5;
  map.origin_y_m = -0.5;
  map.cells.assign(static_cast<size_t>(map.width) * map.height, -1);
  const auto fill = [&](double x0, double y0, double x1, double y1, int8_t value) {
    for (int y = 0; y < map.height; ++y) {
      for (int x = 0; x < map.width; ++x) {
        const Eigen::Vector2d c = map.cellCenter(x, y);
        if (c.x() >= x0 && c.x() <= x1 && c.y() >= y0 && c.y() <= y1) map.cells[static_cast<size_t>(y) * map.width + x] = value;
      }
    }
  };
  fill(0.0, 0.0, 12.0, 9.0, 100);   // walls ...
  fill(0.1, 0.1, 11.9, 8.9, 0);     // ... 10 cm thick
  fill(4.0, 0.1, 4.1, 5.0, 100);    // inner wall from the south
  fill(8.0, 6.0, 9.0, 7.5, 100);    // box
  fill(9.5, 2.0, 9.8, 2.3, 100);    // pillar
  fill(1.0, 7.0, 2.5, 7.2, 100);    // shelf
  return map;
}

LaserScan simulateScan(const LocalizationMap& map, const Pose2& T_map_base, const Pose2& T_base_laser,
                       double sigma_m, std::mt19937_64& rng, int num_beams) {
  LaserScan scan;
  scan.range_min_m = 0.1f;
  scan.range_max_m = 12.0f;
  scan.scan_period_s = 0.1f;
  const Pose2 T_map_laser = T_map_base * T_base_laser;
  std::normal_distribution<double> noise(0.0, sigma_m);
  for (int i = 0; i < num_beams; ++i) {
    const double a = -kPi + 2.0 * kPi * i / num_beams;
    const double yaw = T_map_laser.yaw() + a;
    double r = castRay(map, T_map_laser.translation(), Eigen::Vector2d(std::cos(yaw), std::sin(yaw)), 12.0);
    r = r >= 12.0 ? std::numeric_limits<double>::infinity() : r + (sigma_m > 0 ? noise(rng) : 0.0);
    scan.ranges_m.push_back(static_cast<float>(r));
    scan.angles_rad.push_back(static_cast<float>(a));
    scan.time_offset_s.push_back(0.0f);
    scan.intensities.push_back(0.0f);
  }
  return scan;
}

}  // namespace cairn::localization::testing

namespace cairn::localization::testing {

std::vector<Pose2> loopRoute(double step_m, int laps) {
  const std::vector<Eigen::Vector2d> corners = {{2.0, 6.0}, {6.5, 6.0}, {6.5, 2.0}, {10.5, 3.5}, {10.5, 5.0},
                                                {6.5, 5.5}};
  std::vector<Pose2> poses;
  double yaw = std::atan2(corners[1].y() - corners[0].y(), corners[1].x() - corners[0].x());
  for (int lap = 0; lap < laps; ++lap) {
    for (size_t i = 0; i < corners.size(); ++i) {
      const Eigen::Vector2d a = corners[i];
      const Eigen::Vector2d b = corners[(i + 1) % corners.size()];
      const double heading = std::atan2(b.y() - a.y(), b.x() - a.x());
      const double turn = angleDiff(heading, yaw);
      const int turn_steps = static_cast<int>(std::ceil(std::abs(turn) / 0.2));
      for (int k = 1; k <= turn_steps; ++k) poses.emplace_back(a, yaw + turn * k / turn_steps);
      yaw = heading;
      const double length = (b - a).norm();
      const int steps = static_cast<int>(std::ceil(length / step_m));
      for (int k = 1; k <= steps; ++k) poses.emplace_back(a + (b - a) * k / steps, heading);
    }
  }
  return poses;
}

}  // namespace cairn::localization::testing
