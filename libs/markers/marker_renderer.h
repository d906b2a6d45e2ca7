#pragma once

// Renders what the robot's camera sees of the field: each visible marker's ArUco image
// (with a white quiet zone) is warped into the frame by the homography of its corners,
// on an ideal pinhole image that is then remapped through the lens distortion; the
// image effects come last.

#include <cstdint>
#include <vector>

#include <opencv2/aruco.hpp>
#include <opencv2/core.hpp>

#include "core/options.h"
#include "core/pose2.h"
#include "markers/camera_model.h"
#include "markers/field_layout.h"
#include "markers/image_effects.h"

namespace cairn::markers {

struct RenderOptions {
  int background_grey = 140;
  double quiet_zone_fraction = 0.25;  // white margin around the black square, per side
  double near_clip_m = 0.02;
  template <class V> void visit(V& v) {
    v("background_grey", background_grey, options::Range(0, 255));
    v("quiet_zone_fraction", quiet_zone_fraction, options::Range(0.0, 2.0));
    v("near_clip_m", near_clip_m, options::Range(0.001, 1.0));
  }
};

struct RenderedMarker {
  int id;
  std::array<cv::Point2d, 4> corners_px;  // ArUco order, with distortion
};

class MarkerRenderer {
 public:
  MarkerRenderer(const FieldLayout& layout, const CameraModel& camera, RenderOptions options = {});

  // An 8-bit grey frame from a robot at T_field_base; `visible` gets the markers whose
  // corners all fall inside the image.
  cv::Mat render(const Pose2& T_field_base, const ImageEffects& effects, uint64_t seed,
                 std::vector<RenderedMarker>* visible = nullptr) const;

 private:
  void drawMarker(const MarkerSpec& marker, const Eigen::Isometry3d& T_camera_field, cv::Mat* ideal) const;

  const FieldLayout& layout_;
  const CameraModel& camera_;
  RenderOptions options_;
  cv::Ptr<cv::aruco::Dictionary> dictionary_;
  cv::Mat map_x_, map_y_;  // distorted pixel -> ideal pixel
};

}  // namespace cairn::markers
