#include "localization/sensor_model.h"

#include "localization/beam_model.h"
#include "localization/likelihood_field_model.h"

namespace cairn::localization {

std::unique_ptr<SensorModel> makeSensorModel(const SensorModelOptions& options, const LocalizationMap& map) {
  if (options.model == "beam") return std::make_unique<BeamModel>(options.beam, map);
  return std::make_unique<LikelihoodFieldModel>(options.likelihood_field, map);
}

}  // namespace cairn::localization
