#include "calib/estimator.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include <ceres/ceres.h>

#include "core/angles.h"

namespace cairn::calib {
namespace {

Eigen::Vector3d odometryResidual(const Window& w, const Pose2& predicted) {
  const Eigen::Vector2d dt = w.reference.translation() - predicted.translation();
  return {dt.x(), dt.y(), angleDiff(w.reference.yaw(), predicted.yaw())};
}

using EffectList = std::vector<std::shared_ptr<const Effect>>;

struct WindowCost {
  const EffectList* effects;
  const Predictor* predictor;
  const Window* window;
  double sigma_translation, sigma_yaw;
  bool operator()(double const* const* p, double* r) const {
    const std::vector<const double*> params(p, p + effects->size());
    const Eigen::Vector3d e =
        odometryResidual(*window, predictor->slamIncrement(*effects, params, window->t0_s, window->t1_s));
    const double w = window->translation_constrained ? 1.0 / sigma_translation : 0.0;
    r[0] = e.x() * w;
    r[1] = e.y() * w;
    r[2] = e.z() / sigma_yaw;
    return true;
  }
};

struct GyroCost {
  const EffectList* effects;
  const Predictor* predictor;
  const Window* window;
  double sigma;
  bool operator()(double const* const* p, double* r) const {
    const std::vector<const double*> params(p, p + effects->size());
    const double predicted =
        Predictor::gyroIntegral(*effects, params, window->dyaw_rad, window->t1_s - window->t0_s);
    r[0] = (predictor->measuredGyro(*effects, params, window->t0_s, window->t1_s) - predicted) / sigma;
    return true;
  }
};

// (p - identity) / sigma, with its exact Jacobian.
class PriorCost : public ceres::CostFunction {
 public:
  PriorCost(std::vector<double> mean, std::vector<double> sigma) : mean_(std::move(mean)), sigma_(std::move(sigma)) {
    set_num_residuals(static_cast<int>(mean_.size()));
    mutable_parameter_block_sizes()->push_back(static_cast<int>(mean_.size()));
  }
  bool Evaluate(double const* const* p, double* r, double** J) const override {
    const size_t n = mean_.size();
    for (size_t i = 0; i < n; ++i) r[i] = (p[0][i] - mean_[i]) / sigma_[i];
    if (J && J[0]) {
      std::fill(J[0], J[0] + n * n, 0.0);
      for (size_t i = 0; i < n; ++i) J[0][i * n + i] = 1.0 / sigma_[i];
    }
    return true;
  }

 private:
  std::vector<double> mean_, sigma_;
};

// A range scale changes SLAM's translations, a common scale of both wheel radii the wheels'
// translations and turns alike, the track width the turns alone: a common wheel scale s is
// a range scale s with the track width scaled by s. With all three in the model they share
// one degree of freedom, and the wheels keep their declared mean radius (the ratio is theirs).
struct WheelMeanGauge {
  template <class T> bool operator()(const T* p, T* r) const {
    r[0] = (T(0.5) * (p[0] + p[1]) - T(1.0)) / T(1e-5);
    return true;
  }
};

void solve(FitResult* result, const Predictor& predictor, const std::vector<Window>& windows,
           const FitOptions& options, bool want_covariance) {
  ModelState& model = result->model;
  const EffectList& effects = model.effects;
  ceres::Problem problem;
  std::vector<double*> blocks;
  for (auto& p : model.parameters) blocks.push_back(p.data());
  for (size_t k = 0; k < effects.size(); ++k) {
    problem.AddResidualBlock(new PriorCost(effects[k]->identity(), effects[k]->priorStddev()), nullptr, blocks[k]);
  }
  const bool any_gyro = model.has("gyro_bias_scale");
  if (model.has("wheel_radii") && model.has("range_scale") && model.has("track_width")) {
    for (size_t k = 0; k < effects.size(); ++k) {
      if (effects[k]->name() != "wheel_radii") continue;
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<WheelMeanGauge, 1, 2>(new WheelMeanGauge), nullptr,
                               blocks[k]);
    }
  }
  for (const Window& w : windows) {
    auto* cost = new ceres::DynamicNumericDiffCostFunction<WindowCost, ceres::CENTRAL>(
        new WindowCost{&effects, &predictor, &w, result->sigma[kForward], result->sigma[kHeading]});
    for (const auto& e : effects) cost->AddParameterBlock(static_cast<int>(e->size()));
    cost->SetNumResiduals(3);
    problem.AddResidualBlock(cost, new ceres::HuberLoss(options.huber_sigmas), blocks);
    if (any_gyro && w.has_gyro) {
      auto* gyro = new ceres::DynamicNumericDiffCostFunction<GyroCost, ceres::CENTRAL>(
          new GyroCost{&effects, &predictor, &w, result->sigma[kGyro]});
      for (const auto& e : effects) gyro->AddParameterBlock(static_cast<int>(e->size()));
      gyro->SetNumResiduals(1);
      problem.AddResidualBlock(gyro, new ceres::HuberLoss(options.huber_sigmas), blocks);
    }
  }
  ceres::Solver::Options solver;
  solver.max_num_iterations = options.max_iterations;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  result->converged = summary.termination_type == ceres::CONVERGENCE;
  result->summary = summary.BriefReport();

  result->covariance.assign(effects.size(), Eigen::MatrixXd());
  if (!want_covariance || effects.empty()) return;
  ceres::Covariance::Options covariance_options;
  ceres::Covariance covariance(covariance_options);
  std::vector<std::pair<const double*, const double*>> pairs;
  for (double* b : blocks) pairs.emplace_back(b, b);
  if (!covariance.Compute(pairs, &problem)) return;
  for (size_t k = 0; k < effects.size(); ++k) {
    const int n = static_cast<int>(effects[k]->size());
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> c(n, n);
    covariance.GetCovarianceBlock(blocks[k], blocks[k], c.data());
    result->covariance[k] = c;
  }
}

}  // namespace

const char* componentName(int component) {
  switch (component) {
    case kForward: return "forward_m";
    case kLateral: return "lateral_m";
    case kHeading: return "heading_rad";
    default: return "gyro_rad";
  }
}

std::vector<WindowResidual> computeResiduals(const ModelState& model, const Predictor& predictor,
                                             const std::vector<Window>& windows) {
  std::vector<WindowResidual> out;
  out.reserve(windows.size());
  const auto p = model.pointers();
  for (const Window& w : windows) {
    WindowResidual r;
    r.odometry = odometryResidual(w, predictor.slamIncrement(model.effects, p, w.t0_s, w.t1_s));
    r.translation_constrained = w.translation_constrained;
    if (w.has_gyro) {
      r.has_gyro = true;
      r.gyro_rad = predictor.measuredGyro(model.effects, p, w.t0_s, w.t1_s) - Predictor::gyroIntegral(model.effects, p, w.dyaw_rad, w.t1_s - w.t0_s);
    }
    out.push_back(r);
  }
  return out;
}

ResidualSummary summarize(const std::vector<WindowResidual>& residuals) {
  ResidualSummary s;
  for (const auto& r : residuals) {
    for (int c = r.translation_constrained ? 0 : kHeading; c < 3; ++c) {
      s.rss[c] += r.odometry[c] * r.odometry[c];
      ++s.count[c];
    }
    if (r.has_gyro) {
      s.rss[kGyro] += r.gyro_rad * r.gyro_rad;
      ++s.count[kGyro];
    }
  }
  return s;
}

double profileLogLikelihood(const ResidualSummary& s) {
  double ll = 0.0;
  for (int c = 0; c < kNumComponents; ++c) {
    if (s.count[c] == 0) continue;
    const double variance = std::max(s.rss[c] / s.count[c], 1e-14);
    ll -= 0.5 * s.count[c] * (std::log(2.0 * kPi * variance) + 1.0);
  }
  return ll;
}

double weightedSquares(const ResidualSummary& s, const std::array<double, kNumComponents>& sigma) {
  double sum = 0.0;
  for (int c = 0; c < kNumComponents; ++c) sum += s.rss[c] / (sigma[c] * sigma[c]);
  return sum;
}

std::array<double, kNumComponents> residualScales(const ResidualSummary& s) {
  // Floors keep a near-perfect fit from giving near-infinite weights.
  const std::array<double, kNumComponents> floor{0.002, 0.002, 0.0005, 0.0005};
  std::array<double, kNumComponents> sigma{};
  for (int c = 0; c < kNumComponents; ++c) sigma[c] = std::max(s.rms(c), floor[c]);
  // Forward and lateral share one translation scale.
  const double translation = std::sqrt(0.5 * (sigma[0] * sigma[0] + sigma[1] * sigma[1]));
  sigma[0] = sigma[1] = translation;
  return sigma;
}

FitResult fitModel(const ModelState& initial, const Predictor& predictor, const std::vector<Window>& windows,
                   const FitOptions& options) {
  FitResult result;
  result.model = initial;
  result.sigma = residualScales(summarize(computeResiduals(initial, predictor, windows)));
  solve(&result, predictor, windows, options, false);
  result.sigma = residualScales(summarize(computeResiduals(result.model, predictor, windows)));
  solve(&result, predictor, windows, options, true);
  return result;
}

}  // namespace cairn::calib
