#pragma once

// Localizer <-> bus message conversion, testable without a bus.

#include <string>

#include "cairn/localization_status_t.hpp"
#include "cairn/pose2_stamped_t.hpp"
#include "localization/localizer.h"

namespace cairn::localizer {

cairn::pose2_stamped_t toPoseMsg(const localization::LocalizationEstimate& estimate);
cairn::pose2_stamped_t toCorrectionMsg(const localization::LocalizationEstimate& estimate);
cairn::localization_status_t toStatusMsg(Utime utime, const std::string& algorithm, const std::string& state,
                                         const localization::LocalizerStatus& status,
                                         const localization::LocalizationEstimate& estimate);
// The covariance of an INITIAL_POSE; an all-zero one (no uncertainty given) becomes the default.
Eigen::Matrix3d initialCovariance(const cairn::pose2_stamped_t& msg, const Eigen::Vector3d& default_sigma);

}  // namespace cairn::localizer
