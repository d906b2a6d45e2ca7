#pragma once

#include "bench_result.h"

namespace cairn::bench {

// Simulation with ground truth: wheel odometry alone against the three filters on a
// run with a slip region and a period of IMU vibration.
BenchPart simBench(const std::string& out_dir, double duration_s);

}  // namespace cairn::bench
