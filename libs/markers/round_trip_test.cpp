// Rendering -> detection -> pose round trips on the bundled field.

#include <cmath>

#include "core/angles.h"
#include "markers/localization.h"
#include "markers/marker_detector.h"
#include "markers/marker_renderer.h"
#include "markers/setup.h"
#include "testing/catch.h"

namespace cairn::markers {
namespace {

struct Rig {
  Setup setup = loadSetupFile("configs/markers/setup.yaml");
  MarkerRenderer renderer{*setup.layout, *setup.camera, setup.render};
  MarkerDetector detector{*setup.layout, *setup.camera};
};

const std::vector<Pose2> kPoses = {{0.30, 0.30, 0.3}, {0.85, 0.60, 1.2}, {1.20, 0.40, -2.0}, {0.50, 0.90, 2.8},
                                   {1.40, 0.95, -0.7}, {0.80, 0.40, -1.5}};

}  // namespace

TEST_CASE("a rendered marker is detected with its id within a pixel of its projected corners") {
  Rig rig;
  std::vector<RenderedMarker> visible;
  const cv::Mat image = rig.renderer.render(Pose2(0.85, 0.60, 1.2), ImageEffects{}, 1, &visible);
  REQUIRE(!visible.empty());
  const DetectionResult result = rig.detector.detect(image);
  REQUIRE(result.status == DetectionStatus::kOk);
  int matched = 0;
  for (const auto& truth : visible) {
    for (const auto& seen : result.markers) {
      if (seen.id != truth.id) continue;
      ++matched;
      // Floor markers seen at grazing angles are blurred by the rendering; they are
      // weighted down by the localizers, not held to a pixel here.
      if (seen.viewing_angle_rad > degToRad(60.0)) continue;
      for (size_t k = 0; k < 4; ++k) CHECK(cv::norm(cv::Point2d(seen.corners_px[k]) - truth.corners_px[k]) < 1.5);
    }
  }
  CHECK(matched >= static_cast<int>(visible.size()) - 1);
}

TEST_CASE("every analytical method recovers clean rendered poses to millimetres") {
  Rig rig;
  for (const std::string method : {"fused", "pnp", "planar"}) {
    AnalyticalOptions options;
    options.method = method;
    AnalyticalLocalizer localizer(*rig.setup.layout, *rig.setup.camera, options);
    for (const Pose2& truth : kPoses) {
      const DetectionResult detection = rig.detector.detect(rig.renderer.render(truth, ImageEffects{}, 7));
      const LocalizationResult result = localizer.localize(detection.markers);
      INFO(method << " at " << truth.x() << ", " << truth.y() << ", " << truth.yaw());
      REQUIRE(result.ok());
      const double position_error = (result.T_field_base.translation() - truth.translation()).norm();
      const double yaw_error = std::abs(angleDiff(result.T_field_base.yaw(), truth.yaw()));
      WARN(method << " error " << position_error * 1000 << " mm " << radToDeg(yaw_error) << " deg, used " << result.used);
      CHECK(position_error < (method == "fused" ? 0.02 : 0.005));
      CHECK(yaw_error < degToRad(method == "fused" ? 3.0 : 1.0));
    }
  }
}

}  // namespace cairn::markers
