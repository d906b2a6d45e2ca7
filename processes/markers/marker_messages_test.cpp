#include "marker_messages.h"

#include <cmath>

#include "markers/marker_renderer.h"
#include "markers/setup.h"
#include "testing/catch.h"

namespace cairn::markers {

TEST_CASE("images survive mono8 and png messages and bad bytes give a reason") {
  cv::Mat image(48, 64, CV_8U);
  cv::RNG(3).fill(image, cv::RNG::UNIFORM, 0, 256);
  for (const std::string encoding : {"mono8", "png"}) {
    std::string reason;
    const auto back = fromImageMsg(toImageMsg(5, image, encoding, "camera"), &reason);
    REQUIRE(back);
    CHECK(cv::norm(*back, image, cv::NORM_INF) == 0.0);
  }
  auto msg = toImageMsg(5, image, "png", "camera");
  msg.data.resize(msg.data.size() / 2);
  msg.size_bytes = static_cast<int32_t>(msg.data.size());
  std::string reason;
  CHECK(!fromImageMsg(msg, &reason));
  CHECK(!reason.empty());
  msg = toImageMsg(5, image, "mono8", "camera");
  msg.width_px = 65;
  CHECK(!fromImageMsg(msg, &reason));
}

TEST_CASE("detections round-trip through camera_markers_t and NaN is refused") {
  const Setup setup = loadSetupFile("configs/markers/setup.yaml");
  const MarkerRenderer renderer(*setup.layout, *setup.camera, setup.render);
  const MarkerDetector detector(*setup.layout, *setup.camera);
  const DetectionResult result = detector.detect(renderer.render(Pose2(0.85, 0.6, 1.2), ImageEffects{}, 1));
  REQUIRE(!result.markers.empty());
  auto msg = toMarkersMsg(10, 9, "camera", result);
  CHECK(msg.status == "ok");
  std::string reason;
  const auto back = fromMarkersMsg(msg, &reason);
  REQUIRE(back);
  REQUIRE(back->size() == result.markers.size());
  CHECK((*back)[0].tvec_camera_marker_m == result.markers[0].tvec_camera_marker_m);
  CHECK((*back)[0].corners_px[2] == result.markers[0].corners_px[2]);
  msg.markers[0].tvec_camera_marker_m[1] = NAN;
  CHECK(!fromMarkersMsg(msg, &reason));
}

}  // namespace cairn::markers
