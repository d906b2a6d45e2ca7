#pragma once

#include <memory>
#include <string>

#include "core/options.h"
#include "core/pose2.h"
#include "localization/localization_map.h"
#include "localization/scan_beams.h"

namespace cairn::localization {

// p(scan | pose, map) for a particle filter, as a sum of per-beam log likelihoods.
class SensorModel {
 public:
  virtual ~SensorModel() = default;
  virtual double logLikelihood(const Pose2& T_map_base, const ScanBeams& beams) const = 0;
  // How many terms logLikelihood sums for these beams (for a per-beam average).
  virtual int numTerms(const ScanBeams& beams) const = 0;
};

struct LikelihoodFieldOptions {
  double sigma_hit_m = 0.2;
  double z_hit = 0.95;
  double z_rand = 0.05;
  double max_distance_m = 2.0;  // of the precomputed distance field (nav2 laser_likelihood_max_dist)
  double random_range_m = 12.0;  // the uniform density z_rand spreads over
  template <class V> void visit(V& v) {
    v("sigma_hit_m", sigma_hit_m, options::Range(0.001, 10.0));
    v("z_hit", z_hit, options::Range(0.0, 1.0));
    v("z_rand", z_rand, options::Range(0.0, 1.0));
    v("max_distance_m", max_distance_m, options::Range(0.01, 100.0));
    v("random_range_m", random_range_m, options::Range(0.1, 1000.0));
  }
  bool isValid(std::string* error) const {
    if (z_hit + z_rand > 0.0) return true;
    *error = "z_hit + z_rand must be positive";
    return false;
  }
};

struct BeamModelOptions {
  double sigma_hit_m = 0.2;
  double lambda_short = 0.1;
  double z_hit = 0.5;
  double z_short = 0.05;
  double z_max = 0.05;
  double z_rand = 0.5;
  template <class V> void visit(V& v) {
    v("sigma_hit_m", sigma_hit_m, options::Range(0.001, 10.0));
    v("lambda_short", lambda_short, options::Range(0.0, 100.0));
    v("z_hit", z_hit, options::Range(0.0, 1.0));
    v("z_short", z_short, options::Range(0.0, 1.0));
    v("z_max", z_max, options::Range(0.0, 1.0));
    v("z_rand", z_rand, options::Range(0.0, 1.0));
  }
  bool isValid(std::string* error) const {
    if (z_hit + z_rand > 0.0) return true;
    *error = "z_hit + z_rand must be positive";
    return false;
  }
};

struct SensorModelOptions {
  std::string model = "likelihood_field";  // or "beam"
  LikelihoodFieldOptions likelihood_field;
  BeamModelOptions beam;
  template <class V> void visit(V& v) {
    v("model", model, options::OneOf{"likelihood_field", "beam"});
    v("likelihood_field", likelihood_field);
    v("beam", beam);
  }
};

std::unique_ptr<SensorModel> makeSensorModel(const SensorModelOptions& options, const LocalizationMap& map);

}  // namespace cairn::localization
