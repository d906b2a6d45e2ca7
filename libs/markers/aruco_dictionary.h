#pragma once

#include <string>

#include <opencv2/aruco.hpp>

namespace cairn::markers {

// OpenCV's predefined ArUco dictionary by name (e.g. "DICT_4X4_100"); throws
// std::invalid_argument for names it does not know.
cv::Ptr<cv::aruco::Dictionary> makeDictionary(const std::string& name);

}  // namespace cairn::markers
