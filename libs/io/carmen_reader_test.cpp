#include "io/carmen_reader.h"

#include "core/angles.h"

#include "io/test_support.h"
#include "testing/catch.h"

using namespace cairn::io;
using namespace cairn::io::testing;

namespace {

const char* kLog =
    "# CARMEN Logfile\n"
    "PARAM robot_frontlaser_offset 0.1 nohost 0\n"
    "FLASER 3 1.0 2.0 81.91 0.1 0 0.5 0 0 0.5 100.5 host 100.6\n"
    "ODOM 0.1 0 0.5 0 0 0 0 pippo 0\n"                      // GMapping's echo of the FLASER pose
    "ODOM 0.2 0.1 0.6 0.3 0.1 0 100.7 host 100.8\n"
    "NEFF 14.5\n"
    "RLASER 2 3.0 4.0 1 2 3 1 2 3 101.0 host 101.1\n"
    "ROBOTLASER1 0 -1.57 3.14 0.0175 50.0 0.01 0 2 5.0 6.0 0 0.1 0 0 0 0 0 0 0 0.5 0.5 0 102.0 host 102.1\n"
    "RAWLASER2 0 -2.0 4.0 0.5 30.0 0.01 0 3 1 2 3 1 7 103.0 host 103.1\n"
    "FLASER 2 1.0 2.0 0 0 0 0 0 0 104.0\n";  // very old style: one timestamp

std::vector<CarmenRecord> readAll(CarmenReader& reader) {
  std::vector<CarmenRecord> out;
  while (auto r = reader.next()) out.push_back(*r);
  return out;
}

}  // namespace

TEST_CASE("CARMEN reader reads every supported line type, old and new style") {
  CarmenReader reader(writeTempFile("all.clf", std::string(kLog)));
  const auto records = readAll(reader);
  REQUIRE(records.size() == 7);
  const auto& param = std::get<CarmenParam>(records[0]);
  CHECK(param.name == "robot_frontlaser_offset");
  const auto& flaser = std::get<CarmenLaser>(records[1]);
  CHECK(flaser.ranges_m == std::vector<double>{1.0, 2.0, 81.91});
  CHECK(flaser.fov_rad == Approx(cairn::kPi));
  CHECK(flaser.angular_resolution_rad == Approx(cairn::kPi / 2));
  CHECK(flaser.T_odom_laser.x() == 0.1);
  CHECK(flaser.stamp.ipc_s == 100.5);
  CHECK(flaser.stamp.host == "host");
  const auto& odom = std::get<CarmenOdom>(records[2]);
  CHECK(odom.T_odom_base.y() == 0.1);
  CHECK(odom.tv_mps == 0.3);
  CHECK(std::get<CarmenLaser>(records[3]).rear);
  const auto& robot = std::get<CarmenLaser>(records[4]);
  CHECK(robot.tag == "ROBOTLASER1");
  CHECK(robot.max_range_m == 50.0);
  CHECK(robot.ranges_m.size() == 2);
  CHECK(robot.T_odom_laser.x() == 0.1);
  CHECK(robot.stamp.ipc_s == 102.0);
  const auto& raw = std::get<CarmenLaser>(records[5]);
  CHECK(raw.rear);
  CHECK_FALSE(raw.has_poses);
  CHECK(raw.remissions == std::vector<double>{7});
  CHECK(std::get<CarmenLaser>(records[6]).stamp.ipc_s == 104.0);
  CHECK(reader.skips().count("ODOM echo of FLASER") == 1);
  CHECK(reader.skips().count("record type NEFF not read") == 1);
}

TEST_CASE("CARMEN reader takes gzip input") {
  CarmenReader reader(writeTempGzip("all.log.gz", kLog));
  CHECK(readAll(reader).size() == 7);
}

TEST_CASE("bad CARMEN lines are skipped with their line number, the rest is kept") {
  const std::string log =
      "FLASER 3 1.0 2.0 3.0 0 0 0 0 0 0 1.0 h 1.0\n"
      "FLASER 5 1.0 2.0 0 0 0 0 0 0 2.0 h 2.0\n"     // too few fields for 5 readings
      "FLASER 2 1.0 nan 0 0 0 0 0 0 3.0 h 3.0\n"     // NaN
      "ODOM 0 0 0 0 0 0\n"                           // no stamp
      "ODOM 0 0 x 0 0 0 5.0 h 5.0\n"                 // not a number
      "ODOM 1 1 1 0 0 0 6.0 h 6.0\n";
  CarmenReader reader(writeTempFile("bad.clf", log));
  CHECK(readAll(reader).size() == 2);
  CHECK(reader.skips().count("bad FLASER line") == 2);
  CHECK(reader.skips().count("bad ODOM line") == 2);
  const auto& examples = reader.skips().examples();
  REQUIRE(examples.size() == 2);
  CHECK_THAT(examples[0], Catch::Contains("bad.clf: line 2"));
  CHECK_THAT(examples[1], Catch::Contains("bad.clf: line 4"));
}
