#include "markers/bayes_opt.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include <Eigen/Dense>

namespace cairn::markers {
namespace {

struct Box {
  const BayesOptOptions& o;
  Eigen::Vector2d unit(int layers, int neurons) const {
    const double l = o.max_layers > o.min_layers ? double(layers - o.min_layers) / (o.max_layers - o.min_layers) : 0.0;
    const double n = o.max_neurons > o.min_neurons ? std::log(double(neurons) / o.min_neurons) /
                                                         std::log(double(o.max_neurons) / o.min_neurons)
                                                   : 0.0;
    return {l, n};
  }
};

double matern52(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double length) {
  const double r = std::sqrt(5.0) * (a - b).norm() / length;
  return (1.0 + r + r * r / 3.0) * std::exp(-r);
}

struct Gp {
  std::vector<Eigen::Vector2d> x;
  Eigen::VectorXd alpha;
  Eigen::LLT<Eigen::MatrixXd> llt;
  double length = 0.3, noise = 1e-3;

  // Fits to standardised y; returns the log marginal likelihood.
  double fit(const std::vector<Eigen::Vector2d>& xs, const Eigen::VectorXd& y, double length_in) {
    x = xs;
    length = length_in;
    const Eigen::Index n = static_cast<Eigen::Index>(xs.size());
    Eigen::MatrixXd K(n, n);
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = 0; j < n; ++j) K(i, j) = matern52(xs[size_t(i)], xs[size_t(j)], length);
      K(i, i) += noise;
    }
    llt.compute(K);
    alpha = llt.solve(y);
    const Eigen::MatrixXd L = llt.matrixL();
    return -0.5 * y.dot(alpha) - L.diagonal().array().log().sum();
  }
  void predict(const Eigen::Vector2d& p, double* mean, double* sd) const {
    Eigen::VectorXd k(static_cast<Eigen::Index>(x.size()));
    for (size_t i = 0; i < x.size(); ++i) k(Eigen::Index(i)) = matern52(p, x[i], length);
    *mean = k.dot(alpha);
    const double var = 1.0 + noise - k.dot(llt.solve(k));
    *sd = std::sqrt(std::max(var, 1e-12));
  }
};

double expectedImprovement(double best, double mean, double sd) {
  const double z = (best - mean) / sd;
  const double pdf = std::exp(-0.5 * z * z) / std::sqrt(2.0 * M_PI), cdf = 0.5 * std::erfc(-z / std::sqrt(2.0));
  return (best - mean) * cdf + sd * pdf;
}

}  // namespace

std::vector<BayesOptTrial> bayesianOptimise(const BayesOptOptions& o,
                                            const std::function<double(int, int)>& objective) {
  const Box box{o};
  std::mt19937_64 rng(o.seed);
  std::vector<BayesOptTrial> trials;
  std::set<std::pair<int, int>> seen;
  auto run = [&](int layers, int neurons, double ei, bool initial) {
    seen.insert({layers, neurons});
    trials.push_back({layers, neurons, objective(layers, neurons), ei, initial});
  };
  std::uniform_int_distribution<int> layers(o.min_layers, o.max_layers);
  std::uniform_real_distribution<double> log_neurons(std::log(double(o.min_neurons)), std::log(double(o.max_neurons) + 0.999));
  for (int i = 0; i < o.initial_points; ++i) {
    const int l = layers(rng);
    const int n = std::clamp(static_cast<int>(std::exp(log_neurons(rng))), o.min_neurons, o.max_neurons);
    if (seen.count({l, n})) continue;
    run(l, n, 0.0, true);
  }
  for (int it = 0; it < o.iterations; ++it) {
    std::vector<Eigen::Vector2d> xs;
    Eigen::VectorXd y(static_cast<Eigen::Index>(trials.size()));
    for (size_t i = 0; i < trials.size(); ++i) {
      xs.push_back(box.unit(trials[i].layers, trials[i].neurons));
      y(Eigen::Index(i)) = std::log(std::max(trials[i].objective, 1e-12));
    }
    const double mean = y.mean();
    const double sd = std::max(std::sqrt((y.array() - mean).square().sum() / std::max<double>(1, double(y.size()) - 1)), 1e-9);
    const Eigen::VectorXd ys = (y.array() - mean) / sd;
    Gp gp;
    double best_ll = -1e300, best_length = 0.3;
    for (double length : {0.05, 0.1, 0.2, 0.4, 0.8}) {
      const double ll = gp.fit(xs, ys, length);
      if (ll > best_ll) best_ll = ll, best_length = length;
    }
    gp.fit(xs, ys, best_length);
    const double best = ys.minCoeff();
    double best_ei = -1.0;
    int best_l = o.min_layers, best_n = o.min_neurons;
    for (int l = o.min_layers; l <= o.max_layers; ++l) {
      for (int n = o.min_neurons; n <= o.max_neurons; ++n) {
        if (seen.count({l, n})) continue;
        double m, s;
        gp.predict(box.unit(l, n), &m, &s);
        const double ei = expectedImprovement(best, m, s);
        if (ei > best_ei) best_ei = ei, best_l = l, best_n = n;
      }
    }
    if (best_ei < 0.0) break;  // every point evaluated
    run(best_l, best_n, best_ei, false);
  }
  return trials;
}

}  // namespace cairn::markers
