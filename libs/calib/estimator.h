#pragma once

// Joint estimation of the active effects' parameters in Ceres: every window of the
// reference gives a residual between what SLAM (and the gyro) saw and what the extended
// model predicts from the wheels; each effect adds its prior. In the spirit of Censi et
// al. 2013, "Simultaneous calibration of odometry and sensor parameters for mobile
// robots": intrinsic odometry parameters, the sensor pose and here also time and gyro
// effects are solved together.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "calib/model.h"
#include "calib/windows.h"

namespace cairn::calib {

// Per-window residual components: forward (x) and lateral (y) position, heading, gyro.
enum Component { kForward = 0, kLateral = 1, kHeading = 2, kGyro = 3, kNumComponents = 4 };
const char* componentName(int component);

struct WindowResidual {
  Eigen::Vector3d odometry;  // reference minus prediction in the start frame: x m, y m, yaw rad
  bool translation_constrained = true;  // the window's (false: x and y are not evidence)
  bool has_gyro = false;
  double gyro_rad = 0.0;     // measured minus predicted gyro integral
};

std::vector<WindowResidual> computeResiduals(const ModelState& model, const Predictor& predictor,
                                             const std::vector<Window>& windows);

// Sums of squares and counts per component.
struct ResidualSummary {
  std::array<double, kNumComponents> rss{};
  std::array<int, kNumComponents> count{};
  double rms(int c) const { return count[c] > 0 ? std::sqrt(rss[c] / count[c]) : 0.0; }
  int total() const { return count[0] + count[1] + count[2] + count[3]; }
};
ResidualSummary summarize(const std::vector<WindowResidual>& residuals);
// Gaussian log-likelihood with each component's variance at its maximum-likelihood value.
double profileLogLikelihood(const ResidualSummary& summary);
// Weighted sum of squares with given per-component scales.
double weightedSquares(const ResidualSummary& summary, const std::array<double, kNumComponents>& sigma);

// The residual scale of each component (RMS, floored so that a near-perfect fit cannot give
// near-infinite weights; forward and lateral share one translation scale).
std::array<double, kNumComponents> residualScales(const ResidualSummary& summary);

struct FitOptions {
  int max_iterations = 50;
  double huber_sigmas = 3.0;  // residuals beyond this many sigmas count linearly
};

struct FitResult {
  ModelState model;
  std::vector<Eigen::MatrixXd> covariance;  // per effect; empty when it could not be computed
  std::array<double, kNumComponents> sigma{};  // the residual scales used
  bool converged = false;
  std::string summary;  // Ceres one-line summary
};

// Fits the parameters of every effect in `initial` (starting from its values); the
// residual scales come from the residuals of `initial`, refined once after a first fit.
FitResult fitModel(const ModelState& initial, const Predictor& predictor, const std::vector<Window>& windows,
                   const FitOptions& options = {});

}  // namespace cairn::calib
