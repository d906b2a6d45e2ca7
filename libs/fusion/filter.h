#pragma once

// The interface of the three fusion filters (EKF, UKF, adaptive UKF). The base class
// owns the estimate and guarantees it stays finite: a step that would produce NaN or
// infinity is undone and reported.

#include <memory>

#include <Eigen/Core>

#include "fusion/models.h"

namespace cairn::fusion {

struct FilterUpdate {
  bool accepted = false;
  bool numerical_failure = false;
  double nis = 0.0;  // normalised innovation squared r' S^-1 r (squared Mahalanobis distance)
};

class Filter {
 public:
  virtual ~Filter() = default;
  virtual const char* name() const = 0;
  virtual std::unique_ptr<Filter> clone() const = 0;

  void reset(const Eigen::VectorXd& x, const Eigen::MatrixXd& P);
  const Eigen::VectorXd& state() const { return x_; }
  const Eigen::MatrixXd& covariance() const { return P_; }

  // Advances the estimate by dt seconds; false (and unchanged) on numerical failure.
  bool predict(double dt);
  // Fuses z ~ N(h(x), R). A Mahalanobis distance above gate rejects z (gate <= 0: no
  // gate). source names the input, for filters that keep per-input noise estimates.
  FilterUpdate update(const MeasurementModel& h, const Eigen::VectorXd& z, const Eigen::MatrixXd& R, double gate,
                      int source);

 protected:
  explicit Filter(std::shared_ptr<const ProcessModel> model) : model_(std::move(model)) {}
  Filter(const Filter&) = default;
  Filter& operator=(const Filter&) = default;

  virtual void doPredict(double dt) = 0;
  virtual FilterUpdate doUpdate(const MeasurementModel& h, const Eigen::VectorXd& z, const Eigen::MatrixXd& R,
                                double gate, int source) = 0;
  const ProcessModel& model() const { return *model_; }

  // Shared by the filters: the measurement residual with angles wrapped, the gate,
  // and x += K r with the state's angles wrapped.
  static Eigen::VectorXd residual(const MeasurementModel& h, const Eigen::VectorXd& z, const Eigen::VectorXd& z_hat);
  static bool passesGate(double nis, double gate) { return gate <= 0.0 || nis <= gate * gate; }
  void correct(const Eigen::MatrixXd& K, const Eigen::VectorXd& r);

  Eigen::VectorXd x_;
  Eigen::MatrixXd P_;

 private:
  std::shared_ptr<const ProcessModel> model_;
};

}  // namespace cairn::fusion
