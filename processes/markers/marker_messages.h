#pragma once

// Conversions between the markers library and its LCM messages, unit-tested without a bus.

#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "cairn/camera_markers_t.hpp"
#include "cairn/image_t.hpp"
#include "cairn/pose2_stamped_t.hpp"
#include "core/time.h"
#include "markers/localization.h"
#include "markers/marker_detector.h"

namespace cairn::markers {

// encoding "mono8" or "png". Decoding also takes "bgr8" and "jpeg" (a driver's frames).
cairn::image_t toImageMsg(Utime utime, const cv::Mat& grey, const std::string& encoding, const std::string& frame_id);
// The image, or nullopt with `reason` when the message does not hold a valid one.
std::optional<cv::Mat> fromImageMsg(const cairn::image_t& msg, std::string* reason);

cairn::camera_markers_t toMarkersMsg(Utime utime, Utime image_utime, const std::string& frame_id,
                                     const DetectionResult& result);
// The detections, or nullopt with `reason` (NaN values, a bad count).
std::optional<std::vector<MarkerDetection>> fromMarkersMsg(const cairn::camera_markers_t& msg, std::string* reason);

cairn::pose2_stamped_t toPoseMsg(Utime utime, const LocalizationResult& result, const std::string& frame_id,
                                 const std::string& child_frame_id);

}  // namespace cairn::markers
