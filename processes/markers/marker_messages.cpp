#include "marker_messages.h"

#include <cmath>

#include <opencv2/imgcodecs.hpp>

namespace cairn::markers {

cairn::image_t toImageMsg(Utime utime, const cv::Mat& grey, const std::string& encoding, const std::string& frame_id) {
  cairn::image_t msg;
  msg.utime = utime;
  msg.frame_id = frame_id;
  msg.width_px = grey.cols;
  msg.height_px = grey.rows;
  msg.encoding = encoding;
  if (encoding == "png") {
    cv::imencode(".png", grey, msg.data);
    msg.row_stride_bytes = 0;
  } else {
    const cv::Mat packed = grey.isContinuous() ? grey : grey.clone();
    msg.data.assign(packed.data, packed.data + packed.total());
    msg.row_stride_bytes = grey.cols;
  }
  msg.size_bytes = static_cast<int32_t>(msg.data.size());
  return msg;
}

std::optional<cv::Mat> fromImageMsg(const cairn::image_t& msg, std::string* reason) {
  if (msg.width_px <= 0 || msg.height_px <= 0 || msg.width_px > 20000 || msg.height_px > 20000) {
    *reason = "bad image size";
    return std::nullopt;
  }
  cv::Mat image;
  if (msg.encoding == "mono8" || msg.encoding == "bgr8") {
    const int channels = msg.encoding == "mono8" ? 1 : 3;
    const int64_t stride = msg.row_stride_bytes > 0 ? msg.row_stride_bytes : int64_t{msg.width_px} * channels;
    if (stride < int64_t{msg.width_px} * channels || static_cast<int64_t>(msg.data.size()) < stride * msg.height_px) {
      *reason = msg.encoding + " data does not match width, height and stride";
      return std::nullopt;
    }
    const cv::Mat view(msg.height_px, msg.width_px, channels == 1 ? CV_8U : CV_8UC3, const_cast<uint8_t*>(msg.data.data()),
                       static_cast<size_t>(stride));
    image = view.clone();
  } else if (msg.encoding == "png" || msg.encoding == "jpeg") {
    try {
      image = cv::imdecode(msg.data, cv::IMREAD_GRAYSCALE);
    } catch (const cv::Exception&) {
      image.release();
    }
    if (image.empty()) {
      *reason = msg.encoding + " data does not decode";
      return std::nullopt;
    }
    if (image.cols != msg.width_px || image.rows != msg.height_px) {
      *reason = msg.encoding + " size does not match the message";
      return std::nullopt;
    }
  } else {
    *reason = "unknown encoding '" + msg.encoding + "'";
    return std::nullopt;
  }
  return image;
}

cairn::camera_markers_t toMarkersMsg(Utime utime, Utime image_utime, const std::string& frame_id,
                                     const DetectionResult& result) {
  cairn::camera_markers_t msg;
  msg.utime = utime;
  msg.image_utime = image_utime;
  msg.frame_id = frame_id;
  msg.status = toString(result.status);
  msg.rejected_candidates = result.rejected_candidates;
  for (const auto& d : result.markers) {
    cairn::camera_marker_t m;
    m.id = d.id;
    m.known = d.known;
    for (int k = 0; k < 4; ++k) {
      m.corners_px[k][0] = d.corners_px[static_cast<size_t>(k)].x;
      m.corners_px[k][1] = d.corners_px[static_cast<size_t>(k)].y;
    }
    m.pose_valid = d.pose_valid;
    for (int k = 0; k < 3; ++k) {
      m.rvec_camera_marker[k] = d.rvec_camera_marker[k];
      m.tvec_camera_marker_m[k] = d.tvec_camera_marker_m[k];
      m.rvec_alternative[k] = d.rvec_alternative[k];
      m.tvec_alternative_m[k] = d.tvec_alternative_m[k];
    }
    m.reprojection_error_px = d.reprojection_error_px;
    m.has_alternative = d.has_alternative;
    m.alternative_reprojection_error_px = d.alternative_reprojection_error_px;
    m.viewing_angle_rad = d.viewing_angle_rad;
    m.distance_m = d.distance_m;
    msg.markers.push_back(m);
  }
  msg.num_markers = static_cast<int32_t>(msg.markers.size());
  return msg;
}

std::optional<std::vector<MarkerDetection>> fromMarkersMsg(const cairn::camera_markers_t& msg, std::string* reason) {
  std::vector<MarkerDetection> out;
  for (const auto& m : msg.markers) {
    MarkerDetection d;
    d.id = m.id;
    d.known = m.known;
    double sum = m.reprojection_error_px + m.viewing_angle_rad + m.distance_m + m.alternative_reprojection_error_px;
    for (int k = 0; k < 4; ++k) {
      d.corners_px[static_cast<size_t>(k)] = cv::Point2f(m.corners_px[k][0], m.corners_px[k][1]);
      sum += m.corners_px[k][0] + m.corners_px[k][1];
    }
    for (int k = 0; k < 3; ++k) {
      d.rvec_camera_marker[k] = m.rvec_camera_marker[k];
      d.tvec_camera_marker_m[k] = m.tvec_camera_marker_m[k];
      d.rvec_alternative[k] = m.rvec_alternative[k];
      d.tvec_alternative_m[k] = m.tvec_alternative_m[k];
      sum += m.rvec_camera_marker[k] + m.tvec_camera_marker_m[k] + m.rvec_alternative[k] + m.tvec_alternative_m[k];
    }
    if (!std::isfinite(sum)) {
      *reason = "marker " + std::to_string(m.id) + " has a value that is not finite";
      return std::nullopt;
    }
    d.pose_valid = m.pose_valid;
    d.reprojection_error_px = m.reprojection_error_px;
    d.has_alternative = m.has_alternative;
    d.alternative_reprojection_error_px = m.alternative_reprojection_error_px;
    d.viewing_angle_rad = m.viewing_angle_rad;
    d.distance_m = m.distance_m;
    out.push_back(d);
  }
  return out;
}

cairn::pose2_stamped_t toPoseMsg(Utime utime, const LocalizationResult& result, const std::string& frame_id,
                                 const std::string& child_frame_id) {
  cairn::pose2_stamped_t msg;
  msg.utime = utime;
  msg.frame_id = frame_id;
  msg.child_frame_id = child_frame_id;
  msg.x_m = result.T_field_base.x();
  msg.y_m = result.T_field_base.y();
  msg.yaw_rad = result.T_field_base.yaw();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) msg.covariance[3 * r + c] = result.covariance(r, c);
  }
  return msg;
}

}  // namespace cairn::markers
