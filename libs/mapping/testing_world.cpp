#include "mapping/testing_world.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "core/angles.h"
#include "mapping/ray_casting.h"

namespace cairn::mapping::testing {
namespace {

// Distance along the ray origin + t * direction to the segment, or infinity.
double rayHit(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction, const Segment& s) {
  const Eigen::Vector2d edge = s.b - s.a;
  const double denominator = direction.x() * edge.y() - direction.y() * edge.x();
  if (std::abs(denominator) < 1e-12) return std::numeric_limits<double>::infinity();
  const Eigen::Vector2d w = s.a - origin;
  const double t = (w.x() * edge.y() - w.y() * edge.x()) / denominator;
  const double u = (w.x() * direction.y() - w.y() * direction.x()) / denominator;
  if (t < 0.0 || u < 0.0 || u > 1.0) return std::numeric_limits<double>::infinity();
  return t;
}

}  // namespace

void World::addBox(double x0, double y0, double x1, double y1) {
  segments.push_back({{x0, y0}, {x1, y0}});
  segments.push_back({{x1, y0}, {x1, y1}});
  segments.push_back({{x1, y1}, {x0, y1}});
  segments.push_back({{x0, y1}, {x0, y0}});
}

// Moves walls off the 5 cm cell lattice: a wall exactly on a cell boundary puts its hits
// on either side at random, which real walls do not do.
World offLattice(World world) {
  const Eigen::Vector2d shift(0.013, 0.021);
  for (auto& segment : world.segments) {
    segment.a += shift;
    segment.b += shift;
  }
  return world;
}

World makeRoom() {
  World world;
  world.addBox(-5.0, -4.0, 5.0, 4.0);
  world.addBox(1.0, 1.0, 2.0, 1.6);
  world.addBox(-3.5, -2.5, -2.9, -1.0);
  world.segments.push_back({{-5.0, 2.0}, {-2.0, 2.0}});
  world.segments.push_back({{3.0, -4.0}, {3.0, -2.5}});
  return offLattice(world);
}

World makeLoopWorld() {
  World world;
  world.addBox(-8.0, -6.0, 8.0, 6.0);   // outer wall
  world.addBox(-4.0, -2.0, 4.0, 2.0);   // central block: the loop goes around it
  world.addBox(-7.0, 4.5, -6.0, 5.2);   // clutter, so places differ
  world.addBox(5.5, -5.5, 6.3, -4.6);
  world.addBox(6.5, 3.0, 7.5, 3.4);
  world.segments.push_back({{-8.0, -3.0}, {-6.5, -3.0}});
  world.segments.push_back({{0.0, 6.0}, {0.0, 4.8}});
  world.segments.push_back({{2.0, -6.0}, {2.5, -4.5}});
  return offLattice(world);
}

std::vector<Pose2> loopTrajectory(double step_m, double overlap_m) {
  const std::vector<Eigen::Vector2d> corners = {{-6.0, -4.0}, {6.0, -4.0}, {6.0, 4.0}, {-6.0, 4.0}, {-6.0, -4.0}};
  std::vector<Pose2> poses;
  Pose2 pose(corners[0], 0.0);
  auto driveTo = [&](const Eigen::Vector2d& goal) {
    const Eigen::Vector2d start = pose.translation();
    const int steps = static_cast<int>(std::round((goal - start).norm() / step_m));
    for (int k = 1; k <= steps; ++k) {
      pose = Pose2(start + (goal - start) * k / steps, pose.yaw());
      poses.push_back(pose);
    }
  };
  poses.push_back(pose);
  for (size_t c = 1; c < corners.size(); ++c) {
    driveTo(corners[c]);
    for (int k = 0; k < 9; ++k) {
      pose = Pose2(pose.translation(), pose.yaw() + degToRad(10.0));
      poses.push_back(pose);
    }
  }
  driveTo(corners[0] + Eigen::Vector2d(overlap_m, 0.0));
  return poses;
}

RangeData simulateScan(const World& world, const Pose2& T_world_base, const LidarModel& lidar) {
  RangeData scan;
  const Eigen::Vector2d origin = T_world_base.translation();
  for (int k = 0; k < lidar.num_beams; ++k) {
    const double angle_base = -kPi + 2.0 * kPi * k / lidar.num_beams;
    const Eigen::Vector2d direction_base(std::cos(angle_base), std::sin(angle_base));
    const Eigen::Vector2d direction = T_world_base.rotation() * direction_base;
    double range = std::numeric_limits<double>::infinity();
    for (const auto& segment : world.segments) range = std::min(range, rayHit(origin, direction, segment));
    if (range <= lidar.max_range_m) {
      scan.returns.push_back((range * direction_base).cast<float>());
    } else {
      scan.misses.push_back((lidar.max_range_m * direction_base).cast<float>());
    }
  }
  return scan;
}

ProbabilityGrid mapFromPoses(const World& world, const std::vector<Pose2>& T_world_base, const LidarModel& lidar,
                             int repeats, const ProbabilityGridOptions& options) {
  ProbabilityGrid grid(options, Eigen::Vector2f::Zero());
  for (const auto& pose : T_world_base) {
    const RangeData scan_world = transformRangeData(simulateScan(world, pose, lidar), pose);
    for (int k = 0; k < repeats; ++k) insertRangeData(scan_world, true, &grid);
  }
  return grid;
}

GraphSlamOptions loopWorldSlamOptions(bool run_in_background) {
  GraphSlamOptions options;
  options.local_slam.submaps.num_range_data = 25;
  options.local_slam.real_time_correlative_scan_matcher.angular_search_window_deg = 10.0;
  // Cartographer's translation weight: in this world (2 m corridors, 180 beams, odometry 2%
  // long) the default 2 drifts more along the corridors (mean error 0.045 m, max 0.137 m over
  // the loop) than 10 (0.030 m, 0.052 m); the Kuemmerle logs score better with 2.
  options.local_slam.ceres_scan_matcher.translation_weight = 10.0;
  options.pose_graph.run_in_background = run_in_background;
  options.pose_graph.optimize_every_n_nodes = 40;
  options.pose_graph.constraint_builder.max_constraint_distance_m = 5.0;
  options.pose_graph.constraint_builder.angular_step_range_m = 0.0;  // the farthest point sets the step
  options.pose_graph.constraint_builder.fast_correlative_scan_matcher.linear_search_window_m = 2.0;
  options.pose_graph.constraint_builder.fast_correlative_scan_matcher.angular_search_window_deg = 15.0;
  return options;
}

LoopDrive::LoopDrive(double step_m, bool range_noise) : truth(loopTrajectory(step_m, 4.0)) {
  const World world = makeLoopWorld();
  LidarModel lidar;
  lidar.num_beams = 180;
  lidar.max_range_m = 12.0;
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 0.01);
  Pose2 T_odom_base;
  for (size_t k = 0; k < truth.size(); ++k) {
    if (k > 0) {
      const Pose2 delta = truth[k - 1].between(truth[k]);
      T_odom_base = T_odom_base * Pose2(1.02 * delta.x(), delta.y(), delta.yaw() + degToRad(0.5));
    }
    odometry.push_back(T_odom_base);
    RangeData scan = simulateScan(world, truth[k], lidar);
    if (range_noise) {
      for (auto& p : scan.returns) p *= static_cast<float>(1.0 + noise(rng) / std::max(0.1f, p.norm()));
    }
    scans.push_back(std::move(scan));
  }
}

}  // namespace cairn::mapping::testing
