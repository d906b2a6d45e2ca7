#include "fusion/observation.h"

#include "fusion/covariance.h"

namespace cairn::fusion {
namespace {

ObservableMask configured(const InputOptions& options) {
  ObservableMask mask;
  for (size_t i = 0; i < options.fuse.size(); ++i) mask.set(i, options.fuse[i]);
  return mask;
}

}  // namespace

std::optional<Measurement> prepareMeasurement(const Observation& observation, const InputOptions& options,
                                              bool yaw_rate_includes_gyro_bias, std::string* reason) {
  Measurement m{ObservationModel(observation.present & configured(options), yaw_rate_includes_gyro_bias), {}, {}};
  const std::vector<int>& used = m.model.observables();
  const int n = m.model.dimension();
  if (n == 0) {
    *reason = "carries nothing this input is configured to fuse";
    return std::nullopt;
  }
  m.z.resize(n);
  m.R.resize(n, n);
  const auto fromMessage = [&](int i) { return options.use_message_covariance && observation.covariance(i, i) > 0.0; };
  for (int a = 0; a < n; ++a) {
    const int i = used[static_cast<size_t>(a)];
    m.z(a) = observation.z(i);
    for (int b = 0; b < n; ++b) {
      const int j = used[static_cast<size_t>(b)];
      m.R(a, b) = fromMessage(i) && fromMessage(j) ? observation.covariance(i, j) : 0.0;
    }
    if (!fromMessage(i)) m.R(a, a) = options.variances[static_cast<size_t>(i)];
  }
  if (!m.z.allFinite()) {
    *reason = "a value is not finite";
  } else if (!m.R.allFinite()) {
    *reason = "a covariance entry is not finite";
  } else if (!isPositiveSemiDefinite(m.R)) {
    *reason = "the covariance is not positive semi-definite";
  } else {
    return m;
  }
  return std::nullopt;
}

}  // namespace cairn::fusion
