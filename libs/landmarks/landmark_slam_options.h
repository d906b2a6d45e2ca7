#pragma once

// Options of the landmark SLAM filters (EKF-SLAM and the FastSLAM particle filter): the
// odometry noise, how observations are associated with landmarks, and when a landmark that
// is not seen again is dropped.

#include <string>

#include "core/odometry_motion_model.h"
#include "core/options.h"

namespace cairn::landmarks {

struct AssociationOptions {
  // An observation goes to the nearest landmark whose squared Mahalanobis distance is below
  // gate_chi2 (chi-square, 2 dof: 9.21 is the 99% quantile), each landmark to at most one
  // observation of a scan. It starts a new landmark only when every landmark is beyond
  // new_landmark_chi2; in between it is ambiguous and dropped.
  double gate_chi2 = 9.21;
  double new_landmark_chi2 = 13.82;
  // Associate by the observations' ids instead (data sets and simulators that carry them;
  // the reference against which the gate is judged).
  bool use_known_ids = false;
  template <class V> void visit(V& v) {
    v("gate_chi2", gate_chi2, options::Range(0.01, 1000.0));
    v("new_landmark_chi2", new_landmark_chi2, options::Range(0.01, 1e6));
    v("use_known_ids", use_known_ids);
  }
  bool isValid(std::string* error) const {
    if (new_landmark_chi2 >= gate_chi2) return true;
    *error = "new_landmark_chi2 must be at least gate_chi2";
    return false;
  }
};

struct PruningOptions {
  // A landmark seen confirm_observations times is kept for good. Before that, it is removed
  // once it lay within the sensor's range and field of view max_misses times without being seen.
  int confirm_observations = 3;
  int max_misses = 4;
  template <class V> void visit(V& v) {
    v("confirm_observations", confirm_observations, options::Range(1, 1000000));
    v("max_misses", max_misses, options::Range(1, 1000000));
  }
};

struct FastSlamOptions {
  int particles = 50;
  // "observations": FastSLAM 2.0, each particle's pose drawn from the motion model updated
  // with the scan's associated observations; "motion": FastSLAM 1.0, from the motion model.
  std::string proposal = "observations";
  double resample_threshold = 0.5;  // resample when the effective sample size falls below this share
  int seed = 1;
  template <class V> void visit(V& v) {
    v("particles", particles, options::Range(1, 100000));
    v("proposal", proposal, options::OneOf{"observations", "motion"});
    v("resample_threshold", resample_threshold, options::Range(0.0, 1.0));
    v("seed", seed, options::AtLeast(0));
  }
};

struct LandmarkSlamOptions {
  std::string algorithm = "ekf";  // ekf | fastslam
  OdometryMotionModelOptions motion;
  AssociationOptions association;
  PruningOptions pruning;
  FastSlamOptions fastslam;
  template <class V> void visit(V& v) {
    v("algorithm", algorithm, options::OneOf{"ekf", "fastslam"});
    v("motion", motion);
    v("association", association);
    v("pruning", pruning);
    v("fastslam", fastslam);
  }
};

}  // namespace cairn::landmarks
