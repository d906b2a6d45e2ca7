#include "eval/map_cells.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

namespace cairn::eval {

CellDistanceField::CellDistanceField(const core::GridMap& map, const cv::Mat1b& set, double reach_m)
    : resolution_m_(map.resolution_m), origin_x_m_(map.origin_x_m), origin_y_m_(map.origin_y_m) {
  empty_ = cv::countNonZero(set) == 0;
  if (empty_) return;
  // Padding lets points just outside the grid find set cells at its edge.
  pad_ = static_cast<int>(std::ceil(reach_m / resolution_m_)) + 1;
  cv::Mat1b not_set(set.rows + 2 * pad_, set.cols + 2 * pad_, uint8_t{255});
  not_set(cv::Rect(pad_, pad_, set.cols, set.rows)).setTo(0, set);
  cv::distanceTransform(not_set, distance_cells_, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
}

double CellDistanceField::distanceM(const Eigen::Vector2d& p) const {
  if (empty_) return kInfinity;
  const double fx = std::floor((p.x() - origin_x_m_) / resolution_m_) + pad_;
  const double fy = std::floor((p.y() - origin_y_m_) / resolution_m_) + pad_;
  if (!(fx >= 0 && fy >= 0 && fx < distance_cells_.cols && fy < distance_cells_.rows)) return kInfinity;
  return distance_cells_(static_cast<int>(fy), static_cast<int>(fx)) * resolution_m_;
}

}  // namespace cairn::eval
