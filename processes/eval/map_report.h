#pragma once

// Text and JSON reports of cairn-eval map.

#include <string>

#include <nlohmann/json.hpp>

#include "core/grid_map.h"
#include "core/pose2.h"
#include "eval/map_quality.h"

namespace cairn::evaltool {

struct MapReportHeader {
  std::string map_path;
  const core::GridMap& map;
  std::string truth_source;           // empty without ground truth
  const core::GridMap* truth = nullptr;
  Pose2 T_gt_map;
};

nlohmann::json toJson(const MapReportHeader& header, const eval::MapQualityOptions& options, const eval::MapQuality& q);
std::string toText(const MapReportHeader& header, const eval::MapQuality& q);

}  // namespace cairn::evaltool
