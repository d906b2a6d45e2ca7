#include "calib/scan_effects.h"

#include "calib/scan_drive_test.h"
#include "testing/catch.h"

namespace cairn::calib {
namespace {

using testing::Drive;
using testing::drive;

const Pose2 kMount(0.1, 0.0, 0.0);

// Fits one scan parameter over the drive's first half, scored on its second (as calibrate()
// does): bias readings `value` long, or a sweep of `value`.
ScalarScanFit fit(const Drive& d, bool bias, double lo, double hi) {
  return fitScanScalar(
      [&](double v) {
        ScanModel model;
        (bias ? model.bias_m : model.sweep_s) = bias ? -v : v;
        return scanToMapResiduals(d.scans, d.reference, 0, 0.0, kMount, model, {{-1.0, 15.0}, {15.0, 31.0}},
                                  ScanResidualOptions{}, &d.twists);
      },
      lo, hi, 0.0, 2.0, ScanResidualOptions{}.max_residual_m);
}

}  // namespace

TEST_CASE("the range bias is found from how revisits of the walls disagree") {
  Drive d = drive(kMount, 0.01);
  for (auto& scan : d.scans) {
    for (auto& r : scan.ranges_m) r += 0.05f;
  }
  const ScalarScanFit f = fit(d, true, -0.2, 0.2);
  REQUIRE(f.valid);
  CHECK(f.value == Approx(0.05).margin(0.005));
  CHECK(f.fit_z > 4.0);
  CHECK(f.heldout.t > 2.0);
  CHECK(f.heldout.improvement > 0.2);
  CHECK(f.heldout_after.rms_m < f.heldout_before.rms_m);
  REQUIRE(std::isfinite(f.stddev));
  CHECK(std::abs(f.value - 0.05) < 4.0 * f.stddev + 0.002);
}

TEST_CASE("without a range bias the fitted bias stays near zero and explains nothing") {
  const ScalarScanFit f = fit(drive(kMount, 0.01), true, -0.2, 0.2);
  REQUIRE(f.valid);
  CHECK(std::abs(f.value) < 0.003);
  CHECK(f.heldout.improvement < 0.05);
}

// 0.42 rad/s and 0.84 m/s: a 60 ms sweep bends every scan by 1.4 degrees end to end.
TEST_CASE("the sweep of scans without beam times is found from the motion that bends them") {
  const ScalarScanFit f = fit(drive(kMount, 0.005, 0.06), false, -0.1, 0.1);
  REQUIRE(f.valid);
  CHECK(f.value == Approx(0.06).margin(0.006));
  CHECK(f.fit_z > 4.0);
  CHECK(f.heldout.t > 2.0);
  CHECK(f.heldout_after.rms_m < f.heldout_before.rms_m);
}

TEST_CASE("scans captured at once give no sweep") {
  const ScalarScanFit f = fit(drive(kMount, 0.005), false, -0.1, 0.1);
  REQUIRE(f.valid);
  CHECK(std::abs(f.value) < 0.006);
  CHECK(f.heldout.improvement < 0.05);
}

}  // namespace cairn::calib
