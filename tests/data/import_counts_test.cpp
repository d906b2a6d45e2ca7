// cairn-import on every recording in CAIRN_DATA_DIR: the messages per channel in the
// written LCM log must match the data README, event times must be the messages' own
// utimes, in order. Exits 77 (ctest skip) when the data folder is absent.

#define CATCH_CONFIG_RUNNER
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <string>

#include "bus/log_file.h"
#include "support/process.h"
#include "testing/catch.h"

namespace {

namespace fs = std::filesystem;
const fs::path kData = CAIRN_DATA_DIR;  // CMake cache variable

using Counts = std::map<std::string, int64_t>;

// Imports `file` and returns the messages per channel found in the output log.
Counts importAndCount(const std::string& file) {
  const fs::path out = fs::temp_directory_path() / ("cairn_import_counts_" + fs::path(file).filename().string() + ".lcmlog");
  const std::string log = out.string() + ".txt";
  cairn::testing::ChildProcess import({cairn::testing::binDir() + "/cairn-import", (kData / file).string(), "-o", out.string()}, log);
  const auto code = import.waitFor(std::chrono::seconds(120));
  REQUIRE(code == 0);
  Counts counts;
  cairn::bus::LogReader reader(out.string());
  cairn::Utime previous = std::numeric_limits<cairn::Utime>::min();
  while (auto event = reader.next()) {
    ++counts[event->channel];
    // utime is the first field after LCM's 8-byte fingerprint in every cairn type.
    int64_t utime = 0;
    for (int i = 8; i < 16; ++i) utime = (utime << 8) | event->data.at(static_cast<size_t>(i));
    CHECK(event->utime == utime);
    CHECK(event->utime >= previous);
    previous = event->utime;
  }
  CHECK(reader.problems().empty());
  fs::remove(out);
  return counts;
}

void check(const std::string& file, const Counts& expected) {
  INFO(file);
  const Counts counts = importAndCount(file);
  for (const auto& [channel, n] : expected) {
    INFO(channel);
    CHECK(counts.count(channel) == 1);
    if (counts.count(channel)) CHECK(counts.at(channel) == n);
  }
}

}  // namespace

TEST_CASE("benchmark bags: /scan and /odom counts of README §1c, lidar mount from tf_static") {
  check("slameval-rosbags/intel.sort.bag", {{"LIDAR_SCAN", 13631}, {"ODOM_WHEEL", 26915}, {"TF_STATIC", 1}});
  check("slameval-rosbags/fr079.sort.bag", {{"LIDAR_SCAN", 4934}, {"ODOM_WHEEL", 8951}, {"TF_STATIC", 1}});
  check("slameval-rosbags/mit-csail.sort.bag", {{"LIDAR_SCAN", 1988}, {"ODOM_WHEEL", 1988}, {"TF_STATIC", 1}});
}

TEST_CASE("robot_localization bag: IMU, wheel odometry and GPS counts of README §5") {
  check("robot-localization-bags/test1.bag", {{"IMU", 11865}, {"ODOM_WHEEL", 3952}, {"GPS", 989}});
}

TEST_CASE("mit-csail.clf: 1988 FLASER lines, odometry from their odom fields (README §1b)") {
  check("slameval-mit-csail/mit-csail.clf", {{"LIDAR_SCAN", 1988}, {"ODOM_WHEEL", 1988}});
}

TEST_CASE("radish logs: FLASER count, ODOM lines minus FLASER echoes (README §2)") {
  check("radish-corrected-intel/intel-corrected.log.gz", {{"LIDAR_SCAN", 910}, {"ODOM_WHEEL", 14541 - 910}});
  check("radish-corrected-freiburg-079/freiburg-079-corrected.log.gz", {{"LIDAR_SCAN", 4791}, {"ODOM_WHEEL", 9725 - 4791}});
  check("radish-corrected-csail/csail-corrected.log.gz", {{"LIDAR_SCAN", 406}, {"ODOM_WHEEL", 2394 - 406}});
  check("radish-corrected-freiburg-101/freiburg-101-corrected.log.gz", {{"LIDAR_SCAN", 292}, {"ODOM_WHEEL", 4569 - 292}});
  check("radish-corrected-fhw/fhw-corrected.log.gz", {{"LIDAR_SCAN", 488}, {"ODOM_WHEEL", 13935 - 488}});
  check("radish-corrected-edmonton/edmonton-corrected.log.gz", {{"LIDAR_SCAN", 340}, {"ODOM_WHEEL", 6351 - 340}});
}

TEST_CASE("infinite corridor: garbled stamps (README §2) are dropped, the rest kept") {
  const Counts counts = importAndCount("radish-corrected-infinite-corridor/infinite-corridor-corrected.log.gz");
  // 1,941 FLASER and 18,191 - 1,941 ODOM lines; the negative stamps (4 scans and 41
  // odometry lines) are implausible and dropped, and no other stamp leaves the time line.
  CHECK(counts.at("LIDAR_SCAN") == 1941 - 4);
  CHECK(counts.at("ODOM_WHEEL") == 18191 - 1941 - 41);
}

TEST_CASE("mines exp1.dat: 756 scans with wheel ticks (README §4)") {
  check("breezyslam-mines/exp1.dat", {{"LIDAR_SCAN", 756}, {"WHEEL_TICKS", 756}, {"TF_STATIC", 1}});
}

int main(int argc, char** argv) {
  if (!fs::is_directory(kData)) {
    std::printf("skip: %s not found\n", kData.c_str());
    return 77;
  }
  return Catch::Session().run(argc, argv);
}
