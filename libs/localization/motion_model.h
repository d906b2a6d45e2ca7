#pragma once

#include <random>
#include <string>

#include "core/options.h"
#include "core/pose2.h"

namespace cairn::localization {

// Thrun's odometry motion model (sample_motion_model_odometry): the odometry increment
// as rotate, translate, rotate, each perturbed by noise that grows with the motion.
// alpha1: rotation from rotation, alpha2: rotation from translation, alpha3:
// translation from translation, alpha4: translation from rotation (nav2's alpha1..4).
// "tracked" adds sideways slip (alpha5, per metre and per radian), which skid-steered
// bases show when they turn.
struct MotionModelOptions {
  std::string model = "differential";  // or "tracked"
  double alpha1 = 0.2;
  double alpha2 = 0.2;
  double alpha3 = 0.2;
  double alpha4 = 0.2;
  double alpha5 = 0.1;
  template <class V> void visit(V& v) {
    v("model", model, options::OneOf{"differential", "tracked"});
    v("alpha1", alpha1, options::Range(0.0, 10.0));
    v("alpha2", alpha2, options::Range(0.0, 10.0));
    v("alpha3", alpha3, options::Range(0.0, 10.0));
    v("alpha4", alpha4, options::Range(0.0, 10.0));
    v("alpha5", alpha5, options::Range(0.0, 10.0));
  }
};

class MotionModel {
 public:
  explicit MotionModel(const MotionModelOptions& options) : options_(options) {}
  // A sample of the pose after the robot moved by T_odom_before^-1 * T_odom_after.
  Pose2 sample(const Pose2& T_map_base, const Pose2& T_odom_before, const Pose2& T_odom_after,
               std::mt19937_64& rng) const;

 private:
  MotionModelOptions options_;
};

}  // namespace cairn::localization
