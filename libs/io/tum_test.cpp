#include "io/tum.h"

#include "core/angles.h"
#include "io/test_support.h"
#include "testing/catch.h"

using namespace cairn::io;
using namespace cairn::io::testing;

TEST_CASE("TUM files round-trip stamps to the microsecond and planar poses exactly") {
  const Trajectory trajectory = {{976052857337284LL, cairn::Pose2(1.5, -2.25, 3.0)},
                                 {976052857437284LL, cairn::Pose2(-50.88, -35.83, -3.1)}};
  const auto path = writeTempFile("t.tum", std::string());
  writeTum(path, trajectory);
  const auto result = readTum(path);
  REQUIRE(result.trajectory.size() == 2);
  CHECK(result.skips.total() == 0);
  for (size_t i = 0; i < 2; ++i) {
    CHECK(result.trajectory[i].utime == trajectory[i].utime);
    CHECK(result.trajectory[i].pose.isApprox(trajectory[i].pose, 1e-12));
  }
}

TEST_CASE("TUM lines that are bad or go back in time are skipped") {
  const auto path = writeTempFile("bad.tum", std::string("# t x y z qx qy qz qw\n1.0 0 0 0 0 0 0 1\n"
                                                        "0.5 0 0 0 0 0 0 1\n2.0 0 0 0 0 0 0\n3.0 1 0 0 0 0 0 1\n"));
  const auto result = readTum(path);
  CHECK(result.trajectory.size() == 2);
  CHECK(result.skips.count("non-monotonic timestamp") == 1);
  CHECK(result.skips.count("bad TUM line") == 1);
}

TEST_CASE("TUM lines with absurd values or a quaternion that is not a rotation are bad, with their line") {
  const auto path = writeTempFile("absurd.tum", std::string("1.0 0 0 0 0 0 0 1\n"
                                                             "2.0 1e308 0 0 0 0 0 1\n"
                                                             "3.0 0 0 0 0 0 0 0\n"
                                                             "1e308 0 0 0 0 0 0 1\n"
                                                             "4.0 0 0 0 0 0 0.70710678 0.70710678\n"));
  const auto result = readTum(path);
  REQUIRE(result.trajectory.size() == 2);
  CHECK(result.trajectory[1].pose.yaw() == Approx(cairn::kPi / 2));
  CHECK(result.skips.count("bad TUM pose") == 3);
  REQUIRE(result.skips.examples().size() == 1);
  CHECK_THAT(result.skips.examples()[0], Catch::Contains("absurd.tum: line 2"));
}

TEST_CASE("one TUM stamp far in the future loses only its own line") {
  const auto path = writeTempFile("future.tum", std::string("1.0 0 0 0 0 0 0 1\n9e8 5 0 0 0 0 0 1\n"
                                                             "2.0 1 0 0 0 0 0 1\n3.0 2 0 0 0 0 0 1\n"));
  const auto result = readTum(path);
  REQUIRE(result.trajectory.size() == 3);
  CHECK(result.trajectory.back().pose.x() == 2);
  CHECK(result.skips.count("non-monotonic timestamp") == 1);
  CHECK_THAT(result.skips.examples().at(0), Catch::Contains("future.tum: line 2"));
}
