// The calibrator's log reader on a malformed event: a 42-byte laser_scan_t claiming
// 2^31 - 1 beams is counted as a bad message and skipped, before anything is allocated
// for it (the generated decode alone would size its four arrays first: 32 GiB).

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "bus/log_file.h"
#include "cairn/laser_scan_t.hpp"
#include "cairn/wheel_ticks_t.hpp"
#include "log_input.h"
#include "testing/catch.h"

namespace cairn::calibrate {
namespace {

template <class Msg> void put(bus::LogWriter& log, Utime t, const std::string& channel, const Msg& msg) {
  std::vector<uint8_t> bytes(static_cast<size_t>(msg.getEncodedSize()));
  msg.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  log.write(t, channel, bytes.data(), bytes.size());
}

laser_scan_t scan(Utime t, int beams) {
  laser_scan_t s{};
  s.utime = t;
  s.frame_id = "laser";
  s.range_max_m = 10.0f;
  s.num_beams = beams;
  s.ranges_m.assign(static_cast<size_t>(beams), 2.0f);
  s.angles_rad.assign(static_cast<size_t>(beams), 0.0f);
  s.time_offset_s.assign(static_cast<size_t>(beams), 0.0f);
  s.intensities.assign(static_cast<size_t>(beams), 0.0f);
  return s;
}

// The address space this process uses now, in bytes (VmSize).
rlim_t addressSpace() {
  std::ifstream in("/proc/self/status");
  std::string key;
  long kb = 0;
  while (in >> key) {
    if (key == "VmSize:" && in >> kb) return static_cast<rlim_t>(kb) * 1024;
  }
  return 0;
}

}  // namespace

TEST_CASE("the calibrator's log reader counts a scan claiming 2^31 - 1 beams as bad, without allocating for it") {
  const std::string path = (std::filesystem::temp_directory_path() / ("cairn_calibrate_log_" + std::to_string(getpid()) + ".lcmlog")).string();
  {
    bus::LogWriter log(path);
    for (int i = 0; i < 5; ++i) {
      wheel_ticks_t ticks{};
      ticks.utime = 1'000'000 + 100'000 * i;
      ticks.left_ticks = ticks.right_ticks = 100 * i;
      put(log, ticks.utime, "WHEEL_TICKS", ticks);
    }
    put(log, 1'050'000, "LIDAR_SCAN", scan(1'050'000, 4));
    // An empty scan with its beam count patched to 2^31 - 1 (the count is the last 4 bytes).
    std::vector<uint8_t> claim(static_cast<size_t>(scan(1'150'000, 0).getEncodedSize()));
    scan(1'150'000, 0).encode(claim.data(), 0, static_cast<int>(claim.size()));
    for (size_t i = 0; i < 4; ++i) claim[claim.size() - 4 + i] = i == 0 ? 0x7f : 0xff;
    log.write(1'150'000, "LIDAR_SCAN", claim.data(), claim.size());
    put(log, 1'250'000, "LIDAR_SCAN", scan(1'250'000, 4));
  }
  // In a child process whose address space is limited to 1 GiB beyond what it uses, so that
  // allocating for the claim fails there (std::bad_alloc) instead of paging the machine.
  // Under AddressSanitizer (no limit: its shadow memory) such an allocation aborts anyway.
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
#ifndef __SANITIZE_ADDRESS__
    const rlim_t limit = addressSpace() + (rlim_t{1} << 30);
    const rlimit r{limit, limit};
    setrlimit(RLIMIT_AS, &r);
#endif
    try {
      const LogInput in = readLogInput(path, ChannelOptions{}, "LIDAR_SCAN", "ODOM_WHEEL", sensors::DiffDriveParameters{});
      _exit(in.scans == 2 && in.bad_messages == 1 ? 0 : 1);
    } catch (...) {
      _exit(3);
    }
  }
  int status = 0;
  REQUIRE(waitpid(child, &status, 0) == child);
  std::remove(path.c_str());
  INFO("child: " << (WIFEXITED(status) ? "exit code " + std::to_string(WEXITSTATUS(status)) : "signal " + std::to_string(WTERMSIG(status)))
                 << " (1: wrong counts, 3: an exception)");
  CHECK((WIFEXITED(status) && WEXITSTATUS(status) == 0));
}

}  // namespace cairn::calibrate
