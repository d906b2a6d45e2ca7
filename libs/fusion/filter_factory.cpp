#include "fusion/filter_factory.h"

#include "core/options_check.h"
#include "fusion/adaptive_ukf.h"
#include "fusion/ekf.h"
#include "fusion/planar_motion_model.h"
#include "fusion/ukf.h"

namespace cairn::fusion {
namespace {

StateVector toState(const std::vector<double>& values) { return StateVector(Eigen::Map<const StateVector>(values.data())); }

}  // namespace

std::unique_ptr<Filter> makeFilter(const FilterOptions& options) {
  options::check(options, "fusion filter options");  // options built in code are checked as a config is
  auto model = std::make_shared<PlanarMotionModel>(toState(options.process_noise_density));
  std::unique_ptr<Filter> filter;
  if (options.type == "ukf") {
    filter = std::make_unique<Ukf>(model, options.sigma_points);
  } else if (options.type == "aukf") {
    filter = std::make_unique<AdaptiveUkf>(model, options.sigma_points, options.adaptive);
  } else {
    filter = std::make_unique<Ekf>(model);
  }
  filter->reset(toState(options.initial_state), toState(options.initial_variance).asDiagonal().toDenseMatrix());
  return filter;
}

}  // namespace cairn::fusion
