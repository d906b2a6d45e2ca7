#include "localization/likelihood_field_model.h"

#include <cmath>

namespace cairn::localization {

LikelihoodFieldModel::LikelihoodFieldModel(const LikelihoodFieldOptions& options, const LocalizationMap& map)
    : options_(options),
      field_(map, options.max_distance_m),
      origin_x_m_(map.origin_x_m),
      origin_y_m_(map.origin_y_m),
      inverse_resolution_(1.0 / map.resolution_m) {
  log_p_.reserve(field_.distances().size());
  for (float d : field_.distances()) log_p_.push_back(static_cast<float>(logLikelihoodAtDistance(d)));
  log_p_outside_ = static_cast<float>(logLikelihoodAtDistance(options.max_distance_m));
}

double LikelihoodFieldModel::logLikelihoodAtDistance(double distance_m) const {
  const double s = options_.sigma_hit_m;
  const double hit = options_.z_hit * std::exp(-0.5 * distance_m * distance_m / (s * s));
  return std::log(hit + options_.z_rand / options_.random_range_m);
}

double LikelihoodFieldModel::logLikelihood(const Pose2& T_map_base, const ScanBeams& beams) const {
  const float c = static_cast<float>(std::cos(T_map_base.yaw()));
  const float s = static_cast<float>(std::sin(T_map_base.yaw()));
  // Grid coordinates of the base directly, so the inner loop is two multiply-adds and a read.
  const float inv = static_cast<float>(inverse_resolution_);
  const float gx = static_cast<float>((T_map_base.x() - origin_x_m_) * inverse_resolution_);
  const float gy = static_cast<float>((T_map_base.y() - origin_y_m_) * inverse_resolution_);
  const int width = field_.width();
  const auto uw = static_cast<unsigned>(width);
  const auto uh = static_cast<unsigned>(field_.height());
  const float* table = log_p_.data();
  float sum = 0.0f;
  for (const Eigen::Vector2f& p : beams.endpoints_base) {
    const float x = gx + (c * p.x() - s * p.y()) * inv;
    const float y = gy + (s * p.x() + c * p.y()) * inv;
    const int ix = static_cast<int>(std::floor(x));
    const int iy = static_cast<int>(std::floor(y));
    if (static_cast<unsigned>(ix) < uw && static_cast<unsigned>(iy) < uh) {
      sum += table[iy * width + ix];
    } else {
      sum += log_p_outside_;
    }
  }
  return sum;
}

}  // namespace cairn::localization
