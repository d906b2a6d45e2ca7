#pragma once

// What no physical robot records: a message with such a value is garbage (a corrupt
// record, an uninitialised field) and is dropped and counted by the import, never
// written to the log. Non-finite values count too, except where the message type allows
// them (a laser range of NaN or +inf is "no return").
//
// Limits: stamps in [0, 1e16] us (up to the year 2286) and positions within 1,000 km of
// the odometry origin, as the file readers' (io/plausibility.h); speeds up to 100 m/s and turn rates up to 100 rad/s (fast ground robots
// reach a few m/s and rad/s, gyros saturate near 35 rad/s); accelerations up to 1,000 m/s^2
// (accelerometers saturate at tens of g); ranges up to 100 km; beam angles and yaw within
// 10 rad; covariances up to 1e12 (large finite values mean "unknown"); GPS latitude,
// longitude and an altitude between -10 km and 100 km.

#include <string>
#include <vector>

#include "cairn/gps_fix_t.hpp"
#include "cairn/imu_t.hpp"
#include "cairn/laser_scan_t.hpp"
#include "cairn/static_transform_t.hpp"
#include "cairn/wheel_odometry_t.hpp"
#include "cairn/wheel_ticks_t.hpp"
#include "core/pose2.h"
#include "core/time.h"

namespace cairn::import {

constexpr Utime kMaxPlausibleUtime = 10'000'000'000'000'000;  // 1e16 us, io::kMaxPlausibleStamp_s

// Seconds (CARMEN stamps) to utime; a stamp outside [0, 1e10] s becomes -1, which
// implausible() then rejects, instead of overflowing the conversion.
Utime secondsToPlausibleUtime(double seconds);

// "ranges = 1e+308" when a finite range is beyond any sensor's (checked before the
// conversion to float turns it into +inf, which means "no return"); "" otherwise.
std::string implausibleRanges(const std::vector<double>& ranges_m);

// "NAME x = 1e+308" for a pose beyond 1,000 km; "" otherwise.
std::string implausiblePose(const std::string& name, const Pose2& pose);

// The first implausible field, in words ("x_m = 1e+308"), or "" when the message is plausible.
std::string implausible(const cairn::laser_scan_t& msg);
std::string implausible(const cairn::wheel_odometry_t& msg);
std::string implausible(const cairn::imu_t& msg);
std::string implausible(const cairn::gps_fix_t& msg);
std::string implausible(const cairn::wheel_ticks_t& msg);
std::string implausible(const cairn::static_transform_t& msg);

}  // namespace cairn::import
