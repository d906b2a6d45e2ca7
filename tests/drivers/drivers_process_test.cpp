// Every driver against its device emulator on a pseudo-terminal, over real LCM: the
// driver publishes what the emulator sent (EMU_<CHANNEL>), stamped from the host clock;
// garbage and flipped bits are rejected and counted in STATUS_<DRIVER>; unplugging the
// device (SIGUSR1 to the emulator closes its ptys for a second) is survived.

#include <signal.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "cairn/gps_fix_t.hpp"
#include "cairn/image_t.hpp"
#include "cairn/imu_t.hpp"
#include "cairn/laser_scan_t.hpp"
#include "cairn/twist_command_t.hpp"
#include "cairn/wheel_odometry_t.hpp"
#include "cairn/wheel_ticks_t.hpp"
#include "core/time.h"
#include "driver_rig.h"
#include "testing/catch.h"

namespace cairn {
namespace {

using testing::DriverRig;

template <class Msg> struct Received {
  Msg msg;
  Utime at;  // when the test got it
};

// Every message on `channel`, kept by the returned store (shared with the subscription).
template <class Msg> std::vector<Received<Msg>>& collect(DriverRig& rig, const std::string& channel) {
  auto store = std::make_shared<std::vector<Received<Msg>>>();
  rig.bus().subscribe<Msg>(channel, [store](const Msg& m) { store->push_back({m, wallUtime()}); });
  return *store;
}

// The sent message closest in time to `utime`, if one is within `tolerance_us`.
template <class Msg>
const Msg* closest(const std::vector<Received<Msg>>& sent, Utime utime, Utime tolerance_us) {
  const Msg* best = nullptr;
  Utime best_d = tolerance_us + 1;
  for (const auto& s : sent) {
    const Utime d = std::llabs(s.msg.utime - utime);
    if (d < best_d) {
      best_d = d;
      best = &s.msg;
    }
  }
  return best;
}

bool sameScan(const laser_scan_t& a, const laser_scan_t& b) {
  if (a.num_beams != b.num_beams) return false;
  for (int i = 0; i < a.num_beams; ++i) {
    const bool a_inf = std::isinf(a.ranges_m[i]), b_inf = std::isinf(b.ranges_m[i]);
    if (a_inf != b_inf || (!a_inf && std::abs(a.ranges_m[i] - b.ranges_m[i]) > 1e-4f)) return false;
    if (std::abs(std::remainder(a.angles_rad[i] - b.angles_rad[i], 2 * M_PI)) > 1e-3) return false;
  }
  return true;
}

void unplugAndReplug(DriverRig& rig, const std::string& status_channel, const std::function<size_t()>& count) {
  rig.emulator().signal(SIGUSR1);
  REQUIRE(rig.waitFor([&] {
    const auto* s = rig.status(status_channel);
    return s && s->state.find("waiting for") == 0;
  }, 5.0));
  const size_t before = count();
  REQUIRE(rig.waitFor([&] {
    const auto* s = rig.status(status_channel);
    return s && s->state.find("connected") == 0 && count() > before + 3;
  }, 10.0));
  CHECK(rig.status(status_channel)->state.find("1 reconnects") != std::string::npos);
}

}  // namespace

TEST_CASE("lidar: standard scan revolutions match the emulator at 10 Hz and on time across an unplug") {
  DriverRig rig("lidar");
  auto& sent = collect<laser_scan_t>(rig, "EMU_LIDAR_SCAN");
  auto& got = collect<laser_scan_t>(rig, "LIDAR_SCAN");
  rig.startEmulator("lidar");
  rig.startDriver("lidar", "session: {scan_mode: standard}\n");
  REQUIRE(rig.waitFor([&] { return got.size() >= 12; }, 10.0));
  // Host-clock stamps and this test's own receive times move with the machine's load, so
  // timing is judged on medians and on most revolutions, the content on every one.
  int matched = 0, on_time = 0, regular = 0;
  std::vector<double> delays_ms, periods_ms;
  for (size_t i = 1; i < got.size(); ++i) {
    const auto& scan = got[i].msg;
    delays_ms.push_back(utimeToSeconds(got[i].at - scan.utime - secondsToUtime(scan.scan_period_s)) * 1e3);
    periods_ms.push_back(utimeToSeconds(scan.utime - got[i - 1].msg.utime) * 1e3);
    // The emulator's revolution with this content, among those sent around that time.
    bool same = false;
    for (const auto& e : sent) same = same || (std::llabs(e.msg.utime - scan.utime) < 500'000 && sameScan(scan, e.msg));
    matched += same ? 1 : 0;
    CHECK(scan.num_beams == 400);
    CHECK(scan.scan_period_s == Approx(0.1).margin(0.01));
    CHECK(scan.time_offset_s[399] == Approx(0.09975).margin(0.01));
    CHECK(scan.intensities[0] >= 0.0f);
    regular += std::abs(periods_ms.back() - 100.0) < 30.0 ? 1 : 0;
    on_time += delays_ms.back() < 50.0 ? 1 : 0;
  }
  const int n = static_cast<int>(got.size()) - 1;
  CHECK(matched == n);
  std::sort(delays_ms.begin(), delays_ms.end());
  std::sort(periods_ms.begin(), periods_ms.end());
  std::printf("lidar: %d of %d revolutions equal to the emulator's; period %.1f..%.1f ms (median %.1f); published "
              "%.1f ms (median, max %.1f) after the revolution's end\n",
              matched, n, periods_ms.front(), periods_ms.back(), periods_ms[periods_ms.size() / 2],
              delays_ms[delays_ms.size() / 2], delays_ms.back());
  // One revolution per 100 ms, published within 50 ms after its last beam.
  CHECK(periods_ms[periods_ms.size() / 2] == Approx(100.0).margin(10.0));
  CHECK(delays_ms[delays_ms.size() / 2] < 50.0);
  CHECK(regular >= n * 8 / 10);
  CHECK(on_time >= n * 8 / 10);
  CHECK(rig.dropped("STATUS_LIDAR_DRIVER", "LIDAR_SCAN") == 0);
  unplugAndReplug(rig, "STATUS_LIDAR_DRIVER", [&] { return got.size(); });
  const auto& last = got.back().msg;
  bool same = false;
  for (const auto& e : sent) same = same || (std::llabs(e.msg.utime - last.utime) < 500'000 && sameScan(last, e.msg));
  CHECK(same);
}

TEST_CASE("lidar: express scan counts corrupted capsules and garbage and keeps publishing") {
  DriverRig rig("lidar_express");
  auto& sent = collect<laser_scan_t>(rig, "EMU_LIDAR_SCAN");
  auto& got = collect<laser_scan_t>(rig, "LIDAR_SCAN");
  rig.startEmulator("lidar", 0.01, 0.01);
  rig.startDriver("lidar", "session: {scan_mode: express}\n");
  REQUIRE(rig.waitFor([&] { return got.size() >= 25 && rig.dropped("STATUS_LIDAR_DRIVER", "LIDAR_SCAN") > 0; }, 15.0));
  // Every beam the driver published is one the emulator sent, at its angle.
  int64_t beams = 0, wrong = 0, whole = 0;
  for (const auto& g : got) {
    const laser_scan_t* emu = closest(sent, g.msg.utime, 60'000);
    if (!emu) continue;
    whole += sameScan(g.msg, *emu) ? 1 : 0;
    for (int i = 0; i < g.msg.num_beams; ++i, ++beams) {
      int best = -1;
      for (int j = 0; j < emu->num_beams; ++j) {
        if (std::abs(std::remainder(emu->angles_rad[j] - g.msg.angles_rad[i], 2 * M_PI)) < 1e-3) best = j;
      }
      const bool ok = best >= 0 && (std::isinf(emu->ranges_m[best]) ? std::isinf(g.msg.ranges_m[i])
                                                                     : emu->ranges_m[best] == g.msg.ranges_m[i]);
      wrong += ok ? 0 : 1;
    }
  }
  INFO("beams " << beams << ", wrong " << wrong << ", whole revolutions " << whole << " of " << got.size());
  std::printf("lidar express with faults: %zu revolutions, %ld whole, %ld beams, %ld not as sent, %ld bad frames counted\n",
              got.size(), static_cast<long>(whole), static_cast<long>(beams), static_cast<long>(wrong),
              static_cast<long>(rig.dropped("STATUS_LIDAR_DRIVER", "LIDAR_SCAN")));
  CHECK(beams > 20 * 300);
  CHECK(wrong <= beams / 200);  // a random-garbage capsule can pass an 8-bit XOR, rarely
  CHECK(whole >= static_cast<int64_t>(got.size()) / 2);
}

TEST_CASE("base: CMD_VEL drives the emulated base with matching ticks and a stop when CMD_VEL goes quiet") {
  DriverRig rig("base");
  auto& sent = collect<wheel_ticks_t>(rig, "EMU_WHEEL_TICKS");
  auto& ticks = collect<wheel_ticks_t>(rig, "WHEEL_TICKS");
  auto& odom = collect<wheel_odometry_t>(rig, "ODOM_WHEEL");
  rig.startEmulator("base", 0.02, 0.02, "base: {idle: stop}\n");
  rig.startDriver("base");
  REQUIRE(rig.waitFor([&] { return ticks.size() >= 10; }, 10.0));
  const auto x0 = odom.back().msg;
  twist_command_t cmd{};
  cmd.vx_mps = 0.4;
  // Drive until the base has moved half a metre (by its own odometry), however slow the machine.
  const Utime give_up = wallUtime() + 15'000'000;
  while (odom.back().msg.x_m - x0.x_m < 0.5 && wallUtime() < give_up) {
    cmd.utime = wallUtime();
    rig.bus().publish("CMD_VEL", cmd);
    rig.waitFor([] { return false; }, 0.05);
  }
  CHECK(ticks.back().msg.left_pwm > 0.3f);  // the duty the base applied
  const auto& x1 = odom.back().msg;
  const double moved = x1.x_m - x0.x_m;
  REQUIRE(moved >= 0.5);
  // At the commanded speed, by the odometry's own stamps (the first half second is the ramp).
  CHECK(moved / utimeToSeconds(x1.utime - x0.utime) == Approx(0.4).margin(0.15));
  // No more CMD_VEL: after cmd_timeout_s (0.5 s) the driver sends STOP.
  const size_t n = ticks.size();
  REQUIRE(rig.waitFor([&] { return ticks.size() > n + 10 && ticks.back().msg.left_pwm == 0.0f; }, 5.0));
  Utime stopped_at = 0;
  for (size_t i = n; i < ticks.size() && !stopped_at; ++i) stopped_at = ticks[i].msg.left_pwm == 0.0f ? ticks[i].msg.utime : 0;
  CHECK(utimeToSeconds(stopped_at - cmd.utime) > 0.4);
  CHECK(rig.waitFor([&] { return rig.status("STATUS_BASE_DRIVER")->state.find("stopped") != std::string::npos; }, 5.0));
  // Each published count is one the base sent, stamped when it arrived.
  // Matched by content (a loaded machine can delay a poll by tens of ms); the stamps
  // themselves must be close to the send times in the median.
  size_t matched = 0;
  std::vector<double> stamp_errors_ms;
  for (const auto& t : ticks) {
    Utime nearest = INT64_MAX;
    for (const auto& e : sent) {
      if (e.msg.left_ticks == t.msg.left_ticks && e.msg.right_ticks == t.msg.right_ticks) {
        nearest = std::min<Utime>(nearest, std::llabs(e.msg.utime - t.msg.utime));
      }
    }
    if (nearest < INT64_MAX) {
      ++matched;
      stamp_errors_ms.push_back(utimeToSeconds(nearest) * 1e3);
    }
  }
  std::sort(stamp_errors_ms.begin(), stamp_errors_ms.end());
  REQUIRE(!stamp_errors_ms.empty());
  std::printf("base: %zu of %zu WHEEL_TICKS match; host stamp minus send time: median %.2f ms, max %.2f ms; moved %.3f m\n",
              matched, ticks.size(), stamp_errors_ms[stamp_errors_ms.size() / 2], stamp_errors_ms.back(), moved);
  CHECK(stamp_errors_ms[stamp_errors_ms.size() / 2] < 5.0);
  CHECK(matched == ticks.size());
  CHECK(rig.dropped("STATUS_BASE_DRIVER", "WHEEL_TICKS") > 0);
  const size_t before_unplug = ticks.size();
  unplugAndReplug(rig, "STATUS_BASE_DRIVER", [&] { return ticks.size(); });
  // The base rebooted and counts from 0 again; the driver's counts go on without a jump
  // (the robot stands still: at most a few ticks between messages).
  int64_t largest_step = 0;
  for (size_t i = before_unplug; i < ticks.size(); ++i) {
    largest_step = std::max<int64_t>(largest_step, std::llabs(ticks[i].msg.left_ticks - ticks[i - 1].msg.left_ticks));
  }
  CHECK(largest_step < 50);
  CHECK(sent.back().msg.left_ticks < 50);  // what the rebooted base sends
}

TEST_CASE("imu: WitMotion frames become IMU messages equal to what the emulator sent despite line faults") {
  DriverRig rig("imu");
  auto& sent = collect<imu_t>(rig, "EMU_IMU");
  auto& got = collect<imu_t>(rig, "IMU");
  rig.startEmulator("imu", 0.01, 0.01);
  rig.startDriver("imu");
  REQUIRE(rig.waitFor([&] { return got.size() >= 400 && rig.dropped("STATUS_IMU_DRIVER", "IMU") > 0; }, 10.0));
  // Matched by content among the messages sent within 100 ms: at 200 Hz a late poll of the
  // driver (a loaded machine) can make a neighbour the closest in time.
  const auto same = [](const imu_t& a, const imu_t& b) {
    bool equal = a.has_orientation == b.has_orientation;
    for (int i = 0; i < 3; ++i) {
      equal = equal && std::abs(a.angular_velocity_radps[i] - b.angular_velocity_radps[i]) < 1e-9 &&
              std::abs(a.linear_acceleration_mps2[i] - b.linear_acceleration_mps2[i]) < 1e-9;
    }
    for (int i = 0; i < 4; ++i) equal = equal && std::abs(a.orientation_wxyz[i] - b.orientation_wxyz[i]) < 1e-9;
    return equal;
  };
  size_t matched = 0;
  std::vector<double> stamp_errors_ms;
  for (const auto& g : got) {
    for (const auto& e : sent) {
      if (std::llabs(e.msg.utime - g.msg.utime) < 100'000 && same(e.msg, g.msg)) {
        ++matched;
        stamp_errors_ms.push_back(std::abs(utimeToSeconds(g.msg.utime - e.msg.utime)) * 1e3);
        break;
      }
    }
  }
  std::sort(stamp_errors_ms.begin(), stamp_errors_ms.end());
  if (!stamp_errors_ms.empty()) {
    std::printf("imu: %zu of %zu messages match; host stamp minus send time: median %.2f ms, max %.2f ms\n", matched,
                got.size(), stamp_errors_ms[stamp_errors_ms.size() / 2], stamp_errors_ms.back());
  }
  INFO("matched " << matched << " of " << got.size());
  CHECK(matched >= got.size() * 99 / 100);  // an 8-bit sum lets through 1 in 256 random-noise frames
  REQUIRE(!stamp_errors_ms.empty());
  CHECK(stamp_errors_ms[stamp_errors_ms.size() / 2] < 5.0);
  // 200 Hz, as the sensor sends them.
  const double span = utimeToSeconds(got.back().msg.utime - got.front().msg.utime);
  CHECK(static_cast<double>(got.size()) / span == Approx(200.0 * 0.97).margin(15.0));
  unplugAndReplug(rig, "STATUS_IMU_DRIVER", [&] { return got.size(); });
}

TEST_CASE("gps: NMEA fixes match the emulator's GGA with fix quality across an unplug") {
  DriverRig rig("gps");
  auto& sent = collect<gps_fix_t>(rig, "EMU_GPS");
  auto& got = collect<gps_fix_t>(rig, "GPS");
  rig.startEmulator("gps", 0.05, 0.05);
  rig.startDriver("gps");
  REQUIRE(rig.waitFor([&] { return got.size() >= 6; }, 10.0));
  for (const auto& g : got) {
    const gps_fix_t* emu = closest(sent, g.msg.utime, 100'000);
    REQUIRE(emu);
    CHECK(g.msg.latitude_deg == Approx(emu->latitude_deg).margin(1e-9));
    CHECK(g.msg.longitude_deg == Approx(emu->longitude_deg).margin(1e-9));
    CHECK(g.msg.altitude_m == Approx(emu->altitude_m).margin(1e-6));
    CHECK(g.msg.status == 0);
    CHECK(g.msg.position_covariance_m2[0] > 0.0);
  }
  unplugAndReplug(rig, "STATUS_GPS_DRIVER", [&] { return got.size(); });
}

TEST_CASE("camera: a folder of images is published on CAMERA_IMAGE pixel for pixel and a missing source is waited for") {
  DriverRig rig("camera");
  auto& got = collect<image_t>(rig, "CAMERA_IMAGE");
  const std::string folder = rig.dir() + "/frames";
  std::filesystem::create_directories(folder);
  std::vector<std::vector<uint8_t>> images;
  for (int k = 0; k < 3; ++k) {
    std::vector<uint8_t> pixels(32 * 24);
    for (size_t p = 0; p < pixels.size(); ++p) pixels[p] = static_cast<uint8_t>(p * (k + 1));
    std::ofstream(folder + "/frame_" + std::to_string(k) + ".pgm", std::ios::binary)
        << "P5\n32 24\n255\n" << std::string(pixels.begin(), pixels.end());
    images.push_back(pixels);
  }
  const std::string config = rig.writeConfig("camera.yaml", "extends: @SRC@/configs/drivers/camera.yaml\n"
                                                            "camera: {source: " + folder + ", rate_hz: 20.0, loop: true}\n"
                                                            "encoding: raw\n");
  testing::ChildProcess camera({testing::binDir() + "/cairn-camera-driver", "--config", config, "--lcm-url",
                                rig.bus().url()},
                               rig.dir() + "/camera.log");
  REQUIRE(rig.waitFor([&] { return got.size() >= 6; }, 10.0));
  for (size_t k = 0; k < got.size(); ++k) {
    CHECK(got[k].msg.encoding == "mono8");
    CHECK(got[k].msg.width_px == 32);
    CHECK(got[k].msg.height_px == 24);
    CHECK(got[k].msg.data == images[k % 3]);
  }
  camera.signal(SIGINT);
  CHECK(camera.waitFor(std::chrono::seconds(5)).value_or(-1) == 0);

  // The same frames as an image sequence through VideoCapture, which delivers BGR.
  got.clear();
  const std::string sequence = rig.writeConfig("sequence.yaml", "extends: @SRC@/configs/drivers/camera.yaml\n"
                                                                "camera: {source: " + folder + "/frame_%d.pgm, rate_hz: 20.0, loop: true}\n"
                                                                "encoding: raw\n");
  testing::ChildProcess video({testing::binDir() + "/cairn-camera-driver", "--config", sequence, "--lcm-url",
                               rig.bus().url()},
                              rig.dir() + "/camera_sequence.log");
  REQUIRE(rig.waitFor([&] { return got.size() >= 4; }, 10.0));
  for (const auto& g : got) {
    REQUIRE(g.msg.encoding == "bgr8");
    REQUIRE(g.msg.size_bytes == 32 * 24 * 3);
    std::vector<uint8_t> blue;
    for (int p = 0; p < 32 * 24; ++p) blue.push_back(g.msg.data[3 * p]);
    CHECK((blue == images[0] || blue == images[1] || blue == images[2]));
  }
  video.signal(SIGINT);
  CHECK(video.waitFor(std::chrono::seconds(5)).value_or(-1) == 0);

  const std::string missing = rig.writeConfig("missing.yaml", "extends: @SRC@/configs/drivers/camera.yaml\n"
                                                              "camera: {source: " + rig.dir() + "/no_such.avi}\n");
  testing::ChildProcess waiting({testing::binDir() + "/cairn-camera-driver", "--config", missing, "--lcm-url",
                                 rig.bus().url(), "--name", "camera-missing"},
                                rig.dir() + "/camera_missing.log");
  REQUIRE(rig.waitFor([&] {
    const auto* s = rig.status("STATUS_CAMERA_MISSING");
    return s && s->state.find("waiting for") == 0;
  }, 5.0));
  CHECK_FALSE(waiting.poll().has_value());
}

}  // namespace cairn
