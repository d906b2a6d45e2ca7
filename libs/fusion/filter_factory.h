#pragma once

#include <memory>

#include "fusion/filter.h"
#include "fusion/fusion_options.h"

namespace cairn::fusion {

// The filter named by options.type on the planar motion model, set to the initial
// state and covariance.
std::unique_ptr<Filter> makeFilter(const FilterOptions& options);

}  // namespace cairn::fusion
