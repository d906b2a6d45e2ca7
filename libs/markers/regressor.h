#pragma once

// The learners of the marker study behind one interface: rows of features in, rows of
// targets out (CV_32F, both already scaled by the caller). Each is OpenCV `ml` where
// OpenCV has it: an MLP (ANN_MLP, RPROP or back-propagation, compute bounded by a budget of
// multiply-adds so that runs are deterministic), a random forest (RTrees), an SVM
// (epsilon-SVR, RBF kernel), k nearest neighbours (KNearest, the neighbours' targets
// averaged) and gradient boosting, which OpenCV lacks, as boosted DTrees regression trees
// on the squared loss. Models write themselves into a cv::FileStorage node and read back.

#include <memory>
#include <string>

#include <opencv2/core.hpp>

#include "core/options.h"

namespace cairn::markers {

struct MlpOptions {
  int hidden_layers = 2;
  int neurons = 64;
  int max_epochs = 300;
  double budget_madds = 1e9;  // samples x weights x epochs; below one epoch, a subset of the samples
  // backprop (lr 0.01, momentum 0.1), or rprop (OpenCV's default; it diverged on the
  // 36-sample grid of learned_test.cpp, 0.26 m off)
  std::string train_method = "backprop";
  template <class V> void visit(V& v) {
    v("hidden_layers", hidden_layers, options::Range(1, 11));
    v("neurons", neurons, options::Range(2, 1001));  // ANN_MLP needs two or more
    v("max_epochs", max_epochs, options::Range(1, 100000));
    v("budget_madds", budget_madds, options::Range(1e3, 1e16));
    v("train_method", train_method, options::OneOf{"rprop", "backprop"});
  }
};

struct ForestOptions {
  int trees = 100;
  int max_depth = 20;
  int min_samples = 2;
  template <class V> void visit(V& v) {
    v("trees", trees, options::Range(1, 10000));
    v("max_depth", max_depth, options::Range(1, 64));
    v("min_samples", min_samples, options::Range(1, 10000));
  }
};

struct SvmOptions {
  double c = 1.0;
  double gamma = 0.05;    // RBF exp(-gamma |a - b|^2) on z-scored inputs
  double epsilon = 0.02;  // insensitive zone, in scaled target units
  template <class V> void visit(V& v) {
    v("c", c, options::Range(1e-6, 1e6));
    v("gamma", gamma, options::Range(1e-8, 1e4));
    v("epsilon", epsilon, options::Range(0.0, 10.0));
  }
};

struct KnnOptions {
  int k = 5;
  bool distance_weighted = true;  // neighbours weighted by 1 / distance
  template <class V> void visit(V& v) {
    v("k", k, options::Range(1, 1000));
    v("distance_weighted", distance_weighted);
  }
};

struct BoostingOptions {
  int rounds = 200;
  int max_depth = 4;
  double learning_rate = 0.1;
  int min_samples = 5;
  template <class V> void visit(V& v) {
    v("rounds", rounds, options::Range(1, 100000));
    v("max_depth", max_depth, options::Range(1, 32));
    v("learning_rate", learning_rate, options::Range(1e-4, 1.0));
    v("min_samples", min_samples, options::Range(1, 10000));
  }
};

struct RegressorOptions {
  std::string kind = "mlp";  // mlp, rf, svm, knn, gb (cnn: markers/cnn.h, on images)
  MlpOptions mlp;
  ForestOptions rf;
  SvmOptions svm;
  KnnOptions knn;
  BoostingOptions gb;
  template <class V> void visit(V& v) {
    v("kind", kind, options::OneOf{"mlp", "rf", "svm", "knn", "gb"});
    v("mlp", mlp);
    v("rf", rf);
    v("svm", svm);
    v("knn", knn);
    v("gb", gb);
  }
};

class Regressor {
 public:
  virtual ~Regressor() = default;
  virtual std::string kind() const = 0;
  // inputs: n x features, targets: n x outputs (CV_32F).
  virtual void train(const cv::Mat& inputs, const cv::Mat& targets) = 0;
  virtual bool trained() const = 0;
  virtual cv::Mat predict(const cv::Mat& inputs) const = 0;  // n x outputs
  // Writes into / reads from the current (open) map node.
  virtual void write(cv::FileStorage& fs) const = 0;
  virtual void read(const cv::FileNode& node) = 0;
};

std::unique_ptr<Regressor> makeRegressor(const RegressorOptions& options);

}  // namespace cairn::markers
