#pragma once

#include <vector>

#include "localization/distance_field.h"
#include "localization/sensor_model.h"

namespace cairn::localization {

// Thrun's likelihood field: a beam end point d metres from the nearest obstacle has
// p = z_hit * N(d; 0, sigma) + z_rand / random_range. log p is precomputed per cell, so
// a beam costs one transform and one table read.
class LikelihoodFieldModel : public SensorModel {
 public:
  LikelihoodFieldModel(const LikelihoodFieldOptions& options, const LocalizationMap& map);

  double logLikelihood(const Pose2& T_map_base, const ScanBeams& beams) const override;
  int numTerms(const ScanBeams& beams) const override { return static_cast<int>(beams.endpoints_base.size()); }

  // log p for an end point `distance_m` from the nearest obstacle (the table's formula).
  double logLikelihoodAtDistance(double distance_m) const;
  const DistanceField& distanceField() const { return field_; }

 private:
  LikelihoodFieldOptions options_;
  DistanceField field_;
  std::vector<float> log_p_;
  float log_p_outside_;
  double origin_x_m_, origin_y_m_, inverse_resolution_;
};

}  // namespace cairn::localization
