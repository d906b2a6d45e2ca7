#include "calib/scan_residuals.h"

#include "calib/scan_drive_test.h"

#include "core/angles.h"
#include "testing/catch.h"

namespace cairn::calib {
using testing::Drive;
using testing::drive;

TEST_CASE("scans at their true poses agree with the map of the other scans") {
  const Pose2 mount(0.1, 0.0, 0.0);
  const Drive d = drive(mount);
  const ScanResidualFigures f = scanToMapResiduals(d.scans, d.reference, 0, 0.0, mount, {}, 15.0, 30.0, {});
  CHECK(f.scans == 75);
  CHECK(f.beams > 5000);
  CHECK(f.matchedFraction() > 0.9);
  CHECK(f.rms_m < 0.006);  // voxel thinning and the line fit, no noise
}

TEST_CASE("a heading error in part of the reference shows in the scan-to-map residuals") {
  const Pose2 mount(0.1, 0.0, 0.0);
  Drive d = drive(mount);
  for (auto& p : d.reference) {
    if (p.t_s >= 15.0) p.pose = p.pose * Pose2(0.0, 0.0, degToRad(1.5));
  }
  const ScanResidualFigures f = scanToMapResiduals(d.scans, d.reference, 0, 0.0, mount, {}, 15.0, 30.0, {});
  CHECK(f.rms_m > 0.02);
}

TEST_CASE("a range bias the model removes leaves the residuals as small as without it") {
  const Pose2 mount(0.1, 0.0, 0.0);
  Drive d = drive(mount);
  for (auto& scan : d.scans) {
    for (auto& r : scan.ranges_m) r += 0.08f;
  }
  const ScanResidualFigures biased = scanToMapResiduals(d.scans, d.reference, 0, 0.0, mount, {}, 15.0, 30.0, {});
  const ScanResidualFigures corrected =
      scanToMapResiduals(d.scans, d.reference, 0, 0.0, mount, {1.0, -0.08}, 15.0, 30.0, {});
  CHECK(corrected.rms_m < 0.006);
  CHECK(biased.rms_m > 2.0 * corrected.rms_m);
}

TEST_CASE("scans without a reference pose are not scored") {
  const Pose2 mount(0.1, 0.0, 0.0);
  Drive d = drive(mount);
  d.reference.resize(100);  // SLAM placed only the first 10 s
  const ScanResidualFigures f = scanToMapResiduals(d.scans, d.reference, 0, 0.0, mount, {}, 15.0, 30.0, {});
  CHECK(f.scans == 0);
  CHECK(f.matched == 0);
}

}  // namespace cairn::calib
