#pragma once

// Synthetic maps for the map-metric tests: cells drawn with OpenCV straight into a GridMap.

#include <opencv2/imgproc.hpp>

#include "core/grid_map.h"

namespace cairn::eval::testing {

inline core::GridMap unknownMap(int width, int height, double resolution_m = 0.05) {
  core::GridMap map;
  map.width = width;
  map.height = height;
  map.resolution_m = resolution_m;
  map.cells.assign(static_cast<size_t>(width) * height, -1);
  return map;
}

inline cv::Mat view(core::GridMap& map) { return cv::Mat(map.height, map.width, CV_8SC1, map.cells.data()); }

// A line of cells (x = column, y = row) set to `value`.
inline void drawLine(core::GridMap& map, cv::Point a, cv::Point b, int value = 100, int thickness = 1) {
  cv::line(view(map), a, b, cv::Scalar(value), thickness, cv::LINE_8);
}

inline void fillRect(core::GridMap& map, cv::Point a, cv::Point b, int value) {
  cv::rectangle(view(map), a, b, cv::Scalar(value), cv::FILLED);
}

// A room: free inside [x0, x1] x [y0, y1], one-cell walls on its border, unknown outside.
inline core::GridMap room(int width = 120, int height = 80, int x0 = 10, int y0 = 10, int x1 = 110, int y1 = 70) {
  core::GridMap map = unknownMap(width, height);
  fillRect(map, {x0, y0}, {x1, y1}, 0);
  cv::rectangle(view(map), cv::Point(x0, y0), cv::Point(x1, y1), cv::Scalar(100), 1, cv::LINE_8);
  return map;
}

}  // namespace cairn::eval::testing
