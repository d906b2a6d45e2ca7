// cairn-feature-extractor offline over a simulated log with motion distortion on (the
// default preset): SCAN_FILTERED and SCAN_FEATURES for every LIDAR_SCAN, de-skewed
// (time offsets zero), features present, and two runs byte-identical.

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "cairn/laser_scan_t.hpp"
#include "cairn/scan_features_t.hpp"
#include "support/log_messages.h"
#include "support/process.h"
#include "testing/catch.h"

namespace cairn {
namespace {

using namespace std::chrono_literals;

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void runOrFail(const std::vector<std::string>& argv, const std::string& console, std::chrono::milliseconds timeout) {
  testing::ChildProcess child(argv, console);
  const auto code = child.waitFor(timeout);
  if (code != 0) FAIL(argv[0] << " exited with " << code.value_or(-1) << ": " << readFile(console));
}

TEST_CASE("cairn-feature-extractor offline: both channels for every scan, de-skewed, deterministic") {
  const auto dir = std::filesystem::temp_directory_path() / ("cairn_feature_extractor_test_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string sim_log = (dir / "sim.lcmlog").string();
  const std::string src = testing::sourceDir();
  runOrFail({testing::binDir() + "/cairn-sim", "--config", src + "/configs/sim.yaml", "--duration", "30", "-o", sim_log},
            (dir / "sim.txt").string(), 120s);
  for (const char* run : {"a", "b"}) {
    runOrFail({testing::binDir() + "/cairn-feature-extractor", "--config", src + "/configs/feature_extractor.yaml",
               "--offline", sim_log, "-o", (dir / (std::string("fe_") + run + ".lcmlog")).string()},
              (dir / (std::string("fe_") + run + ".txt")).string(), 60s);
  }
  const std::string out = (dir / "fe_a.lcmlog").string();
  CHECK(readFile(out) == readFile((dir / "fe_b.lcmlog").string()));

  const auto scans = testing::logMessages<cairn::laser_scan_t>(sim_log, "LIDAR_SCAN");
  const auto filtered = testing::logMessages<cairn::laser_scan_t>(out, "SCAN_FILTERED");
  const auto features = testing::logMessages<cairn::scan_features_t>(out, "SCAN_FEATURES");
  REQUIRE(scans.size() > 250);  // 10 Hz for 30 s
  REQUIRE(filtered.size() == scans.size());
  REQUIRE(features.size() == scans.size());
  bool distorted_input = false;
  size_t corners = 0, flats = 0, deskewed = 0;
  for (size_t i = 0; i < scans.size(); ++i) {
    CHECK(filtered[i].utime == scans[i].utime);
    CHECK(features[i].utime == scans[i].utime);
    CHECK(filtered[i].num_beams == scans[i].num_beams);
    for (float t : scans[i].time_offset_s) distorted_input = distorted_input || t > 0.0f;
    bool zero = true;
    for (float t : filtered[i].time_offset_s) zero = zero && t == 0.0f;
    deskewed += zero ? 1 : 0;
    int valid_in = 0, valid_out = 0;
    for (int b = 0; b < scans[i].num_beams; ++b) {
      valid_in += scans[i].ranges_m[b] >= scans[i].range_min_m && scans[i].ranges_m[b] <= scans[i].range_max_m;
      valid_out += std::isfinite(filtered[i].ranges_m[b]);
    }
    CHECK(valid_out <= valid_in);
    CHECK(valid_out > valid_in / 2);
    CHECK(features[i].num_corners <= 6 * 20);
    corners += features[i].num_corners;
    flats += features[i].num_flats;
  }
  CHECK(distorted_input);
  CHECK(deskewed + 1 >= scans.size());  // only the first sweep can start before the first odometry
  CHECK(corners > scans.size());  // the corridor world has corners in nearly every sweep
  CHECK(flats > 50 * scans.size());

  // Without odometry every sweep still comes out, filtered but not de-skewed, and is counted.
  const std::string no_odom = (dir / "no_odom.yaml").string();
  std::ofstream(no_odom) << "extends: " << src << "/configs/feature_extractor.yaml\n"
                         << "process: {odometry_channel: NO_SUCH_CHANNEL}\n";
  const std::string out_no_odom = (dir / "fe_no_odom.lcmlog").string();
  runOrFail({testing::binDir() + "/cairn-feature-extractor", "--config", no_odom, "--offline", sim_log, "-o", out_no_odom},
            (dir / "fe_no_odom.txt").string(), 60s);
  const auto raw = testing::logMessages<cairn::laser_scan_t>(out_no_odom, "SCAN_FILTERED");
  CHECK(raw.size() == scans.size());
  CHECK(testing::logMessages<cairn::scan_features_t>(out_no_odom, "SCAN_FEATURES").size() == scans.size());
  CHECK(readFile((dir / "fe_no_odom.txt").string()).find(std::to_string(scans.size()) + " without odometry") !=
        std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace cairn
