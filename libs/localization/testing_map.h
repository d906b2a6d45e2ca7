#pragma once

#include <random>
#include <vector>

#include "core/laser_scan.h"
#include "localization/localization_map.h"

namespace cairn::localization::testing {

// A 12 x 9 m room at 5 cm with an inner wall, a box and a pillar: no symmetry, so one
// scan fixes the pose. Unknown outside the walls.
LocalizationMap makeRoom();

// A 360-beam lidar at T_map_base * T_base_laser, by ray casting in the map, with
// Gaussian range noise (sigma_m) and 12 m range.
LaserScan simulateScan(const LocalizationMap& map, const Pose2& T_map_base, const Pose2& T_base_laser,
                       double sigma_m, std::mt19937_64& rng, int num_beams = 360);

}  // namespace cairn::localization::testing

namespace cairn::localization::testing {

// Poses every step_m along a closed loop through the room's free space, heading along it
// (turns happen in place at the corners, in steps of at most 0.2 rad).
std::vector<Pose2> loopRoute(double step_m, int laps = 1);

}  // namespace cairn::localization::testing
