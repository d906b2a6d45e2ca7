#pragma once

// Test-only: a world of line segments and a simulated lidar, to build scans with known truth.

#include <vector>

#include <Eigen/Core>

#include "core/pose2.h"
#include "mapping/graph_slam.h"
#include "mapping/probability_grid.h"
#include "mapping/range_data.h"

namespace cairn::mapping::testing {

struct Segment {
  Eigen::Vector2d a;
  Eigen::Vector2d b;
};

struct World {
  std::vector<Segment> segments;
  void addBox(double x0, double y0, double x1, double y1);
};

// A 10 m x 8 m room with a few boxes and an inner wall: asymmetric, so matches are unique.
World makeRoom();
// Two rooms joined by corridors around a central block: a loop of about 30 m.
World makeLoopWorld();

// Options for the loop world: Cartographer's defaults with smaller submaps and search
// windows, so that a 30 m loop closes in a test-sized run.
GraphSlamOptions loopWorldSlamOptions(bool run_in_background);

struct LidarModel {
  int num_beams = 360;
  double max_range_m = 20.0;
};

// Points (in the base frame) where the beams from T_world_base hit; beams with no hit
// within range are returned as misses at max range.
RangeData simulateScan(const World& world, const Pose2& T_world_base, const LidarModel& lidar);

// A grid mapped from scans taken at the given poses (the world frame is the grid frame),
// each inserted `repeats` times so that walls reach the confidence of a full submap.
ProbabilityGrid mapFromPoses(const World& world, const std::vector<Pose2>& T_world_base, const LidarModel& lidar,
                             int repeats = 8, const ProbabilityGridOptions& options = {});

// Ground-truth poses driving once around the central block of makeLoopWorld() and on past
// the start, `step_m` apart on straights and turning in place 10 degrees a step at corners.
std::vector<Pose2> loopTrajectory(double step_m, double overlap_m);

// A drive around makeLoopWorld() on loopTrajectory(step_m, 4 m): wheel odometry with a 2%
// scale error and 0.5 degrees per step, and 180-beam, 12 m scans, with 1 cm range noise
// (seeded) when `range_noise`. Step k is stamped stamp(k), 10 Hz.
struct LoopDrive {
  explicit LoopDrive(double step_m = 0.3, bool range_noise = true);
  static Utime stamp(size_t k) { return 1'000'000 + static_cast<Utime>(k) * 100'000; }
  std::vector<Pose2> truth;
  std::vector<Pose2> odometry;  // T_odom_base
  std::vector<RangeData> scans;
};

}  // namespace cairn::mapping::testing
