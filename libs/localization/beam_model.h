#pragma once

#include "localization/sensor_model.h"

namespace cairn::localization {

// The distance from `origin` along the unit `direction` to the first occupied cell of
// the map (Amanatides-Woo cell walk), or max_range_m if there is none within it.
double castRay(const LocalizationMap& map, const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
               double max_range_m);

// Thrun's beam model: each beam's range against the range ray-cast in the map, as a
// mixture of a Gaussian hit, an exponential short reading, a max-range spike and a
// uniform. Costs a ray cast per beam and particle: an option for small particle counts.
class BeamModel : public SensorModel {
 public:
  BeamModel(const BeamModelOptions& options, const LocalizationMap& map) : options_(options), map_(map) {}

  double logLikelihood(const Pose2& T_map_base, const ScanBeams& beams) const override;
  int numTerms(const ScanBeams& beams) const override {
    return static_cast<int>(beams.ranges_m.size() + beams.max_range_angles_base_rad.size());
  }
  // p(range | expected range) for one beam.
  double beamProbability(double range_m, double expected_m, double max_range_m) const;

 private:
  BeamModelOptions options_;
  const LocalizationMap& map_;
};

}  // namespace cairn::localization
