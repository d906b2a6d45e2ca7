#include "localization/localizer_factory.h"

#include "core/angles.h"
#include "core/options_check.h"

namespace cairn::localization {

std::unique_ptr<Localizer> makeLocalizer(const LocalizerOptions& options, LocalizationMap map) {
  options::check(options, "localizer options");  // options built in code are checked as a config is
  const UpdateGate gate{options.update_min_distance_m, degToRad(options.update_min_angle_deg)};
  if (options.algorithm == "scan_to_map") return std::make_unique<ScanToMap>(options.scan_to_map, std::move(map), gate);
  return std::make_unique<Amcl>(options.amcl, std::move(map), gate);
}

}  // namespace cairn::localization
