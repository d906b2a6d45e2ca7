#pragma once

#include "planning/local_controller.h"

namespace cairn::planning {

class PurePursuitController : public LocalController {
 public:
  PurePursuitController(const PurePursuitOptions& options, const VelocityLimits& limits)
      : options_(options), limits_(limits) {}
  Twist compute(const ControlInput& input) override;

 private:
  PurePursuitOptions options_;
  VelocityLimits limits_;
  double last_speed_mps_ = 0.0;
};

}  // namespace cairn::planning
