#pragma once

#include <memory>
#include <string>

#include "localization/amcl.h"
#include "localization/scan_to_map.h"

namespace cairn::localization {

struct LocalizerOptions {
  std::string algorithm = "amcl";  // or "scan_to_map"
  double update_min_distance_m = 0.2;  // nav2 update_min_d
  double update_min_angle_deg = 11.5;  // nav2 update_min_a (0.2 rad)
  BeamSelectionOptions beams;
  AmclOptions amcl;
  ScanToMapOptions scan_to_map;
  template <class V> void visit(V& v) {
    v("algorithm", algorithm, options::OneOf{"amcl", "scan_to_map"});
    v("update_min_distance_m", update_min_distance_m, options::Range(0.0, 100.0));
    v("update_min_angle_deg", update_min_angle_deg, options::Range(0.0, 360.0));
    v("beams", beams);
    v("amcl", amcl);
    v("scan_to_map", scan_to_map);
  }
};

std::unique_ptr<Localizer> makeLocalizer(const LocalizerOptions& options, LocalizationMap map);

}  // namespace cairn::localization
