// Bad input gives a status and no pose: no marker, an unknown id, a grazing view, a
// corrupt image; and a pose gate that keeps the output from jumping.

#include <opencv2/imgproc.hpp>

#include "markers/localization.h"
#include "markers/marker_detector.h"
#include "markers/marker_renderer.h"
#include "markers/pose_gate.h"
#include "markers/setup.h"
#include "testing/catch.h"

namespace cairn::markers {
namespace {

struct Rig {
  Setup setup = loadSetupFile("configs/markers/setup.yaml");
  MarkerRenderer renderer{*setup.layout, *setup.camera, setup.render};
  MarkerDetector detector{*setup.layout, *setup.camera};
  AnalyticalLocalizer planar{*setup.layout, *setup.camera, AnalyticalOptions{}};
};

}  // namespace

TEST_CASE("an image without markers gives no_markers and no pose") {
  Rig rig;
  const cv::Mat blank(480, 640, CV_8U, cv::Scalar(140));
  const auto detection = rig.detector.detect(blank);
  CHECK(detection.status == DetectionStatus::kNoMarkers);
  CHECK(rig.planar.localize(detection.markers).status == LocalizationStatus::kNoMarkers);
  // Facing the south wall from close by: nothing in view.
  const auto facing_wall = rig.detector.detect(rig.renderer.render(Pose2(0.7, 0.25, -1.5), ImageEffects{}, 1));
  CHECK(facing_wall.status == DetectionStatus::kNoMarkers);
}

TEST_CASE("corrupt, wrong-size and wrong-type images give a status, not a crash") {
  Rig rig;
  CHECK(rig.detector.detect(cv::Mat()).status == DetectionStatus::kCorruptImage);
  CHECK(rig.detector.detect(cv::Mat(480, 640, CV_32F, cv::Scalar(0.5))).status == DetectionStatus::kCorruptImage);
  CHECK(rig.detector.detect(cv::Mat(10, 10, CV_8U, cv::Scalar(0))).status == DetectionStatus::kWrongSize);
  cv::Mat noise(480, 640, CV_8U);
  cv::RNG(7).fill(noise, cv::RNG::UNIFORM, 0, 256);
  const auto detection = rig.detector.detect(noise);
  CHECK(detection.status == DetectionStatus::kNoMarkers);
  // A colour image of a real view still works.
  cv::Mat colour;
  cv::cvtColor(rig.renderer.render(Pose2(0.85, 0.6, 1.2), ImageEffects{}, 1), colour, cv::COLOR_GRAY2BGR);
  CHECK(rig.detector.detect(colour).status == DetectionStatus::kOk);
}

TEST_CASE("a marker id the field does not have is reported and not used") {
  Rig rig;
  FieldLayoutOptions with_stranger = rig.setup.layout->options();
  with_stranger.markers.push_back({90, "floor", 0.70, 0.20, 0.0, 0.0, 0.06});
  const FieldLayout other(with_stranger);
  const MarkerRenderer renderer(other, *rig.setup.camera, rig.setup.render);
  // Facing -y at (0.7, 0.55): only the stranger (id 90) and floor markers far ahead.
  const auto detection = rig.detector.detect(renderer.render(Pose2(0.70, 0.45, -1.5708), ImageEffects{}, 1));
  bool saw_stranger = false;
  for (const auto& marker : detection.markers) {
    if (marker.id == 90) {
      saw_stranger = true;
      CHECK(!marker.known);
      CHECK(!marker.pose_valid);
    }
  }
  REQUIRE(saw_stranger);
  const auto result = rig.planar.localize(detection.markers);
  CHECK(result.unknown_id == 1);
  // Only the stranger alone gives no pose at all.
  std::vector<MarkerDetection> only_stranger;
  for (const auto& marker : detection.markers) {
    if (marker.id == 90) only_stranger.push_back(marker);
  }
  const auto alone = rig.planar.localize(only_stranger);
  CHECK(alone.status == LocalizationStatus::kNoUsableMarkers);
  CHECK(alone.unknown_id == 1);
}

TEST_CASE("markers seen at a grazing angle are counted and left out") {
  Rig rig;
  auto detection = rig.detector.detect(rig.renderer.render(Pose2(0.85, 0.6, 1.2), ImageEffects{}, 1));
  REQUIRE(detection.markers.size() >= 2);
  for (auto& marker : detection.markers) marker.viewing_angle_rad = 1.55;
  for (const std::string method : {"fused", "pnp", "planar"}) {
    AnalyticalOptions options;
    options.method = method;
    const auto result = AnalyticalLocalizer(*rig.setup.layout, *rig.setup.camera, options).localize(detection.markers);
    CHECK(result.status == LocalizationStatus::kNoUsableMarkers);
    CHECK(result.grazing == static_cast<int>(detection.markers.size()));
  }
}

TEST_CASE("a marker whose corners do not fit the others is rejected by the planar fit") {
  Rig rig;
  auto detection = rig.detector.detect(rig.renderer.render(Pose2(0.85, 0.6, 1.2), ImageEffects{}, 1));
  REQUIRE(detection.markers.size() >= 3);
  // Swap one marker's id for another's: its corners now claim the wrong place.
  detection.markers[0].id = detection.markers[0].id == 57 ? 58 : 57;
  const auto result = rig.planar.localize(detection.markers);
  REQUIRE(result.ok());
  CHECK(result.outliers >= 1);
  CHECK((result.T_field_base.translation() - Eigen::Vector2d(0.85, 0.6)).norm() < 0.005);
}

TEST_CASE("the pose gate rejects a jump and follows a robot that really moved") {
  PoseGate gate(PoseGateOptions{});
  CHECK(gate.accept(0, Pose2(0.5, 0.5, 0.0)));
  CHECK(gate.accept(100'000, Pose2(0.55, 0.5, 0.0)));
  CHECK(!gate.accept(200'000, Pose2(1.5, 1.0, 0.0)));  // 1 m in 0.1 s
  CHECK(gate.accept(300'000, Pose2(0.6, 0.5, 0.0)));
  CHECK(!gate.accept(400'000, Pose2(1.5, 1.0, 2.0)));
  CHECK(!gate.accept(500'000, Pose2(1.5, 1.0, 2.0)));
  CHECK(gate.accept(600'000, Pose2(1.5, 1.0, 2.0)));  // three in a row: kidnapped, follow
  CHECK(gate.rejected() == 3);
}

}  // namespace cairn::markers
