#pragma once

#include "bench_result.h"

namespace cairn::bench {

// Microseconds per IMU and per odometry update of each filter, against a trivial
// dead-reckoning baseline in the same run, and the share of one core they take at
// 400 Hz IMU + 50 Hz odometry.
BenchPart speedBench(const std::string& fusion_config);

}  // namespace cairn::bench
