#pragma once

// A small convolutional network that regresses the robot's pose from the camera frame,
// trained here on the CPU: the frame shrunk to a thumbnail (area averaging), then per
// stage a 3x3 convolution (zero padding), ReLU and 2x2 max-pooling, then one hidden fully
// connected ReLU layer and a linear output (x, y, sin yaw, cos yaw, scaled by the
// caller). Mean squared error, Adam, mini-batches in a seeded order; He initialisation
// from the seed, so a run is the same every time. Convolutions are im2col + Eigen
// products on one thread.
//
// Why not libtorch: Debian 12's libtorch-dev (1.13) installs 14 packages, ~220 MB, and
// brings Protobuf, which cairn does not use; the network the study needs is this small.

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/options.h"

namespace cairn::markers {

struct CnnOptions {
  int input_width = 80;
  int input_height = 60;
  std::vector<int> channels = {8, 16, 32};  // one convolution stage each
  int hidden = 64;
  int epochs = 40;
  int batch = 16;
  double learning_rate = 1e-3;
  uint64_t seed = 1;
  template <class V> void visit(V& v) {
    v("input_width", input_width, options::Range(4, 1024));
    v("input_height", input_height, options::Range(4, 1024));
    v("channels", channels);
    v("hidden", hidden, options::Range(1, 4096));
    v("epochs", epochs, options::Range(0, 100000));
    v("batch", batch, options::Range(1, 4096));
    v("learning_rate", learning_rate, options::Range(1e-7, 1.0));
    v("seed", seed);
  }
  bool isValid(std::string* error) const;  // 1-6 stages of 1-256 channels, input not pooled below 1 px
};

// The network's input from a grey frame (8-bit, any size): resized by area averaging to
// the input size, as 8-bit. Training thumbnails and live frames both go through it.
cv::Mat cnnThumbnail(const cv::Mat& grey, const CnnOptions& options);

class Cnn {
 public:
  using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  Cnn(CnnOptions options, int outputs);

  // thumbnails: 8-bit, input size; targets: n x outputs (CV_32F). Returns the mean
  // training loss of each epoch.
  std::vector<double> train(const std::vector<cv::Mat>& thumbnails, const cv::Mat& targets);
  cv::Mat predict(const std::vector<cv::Mat>& thumbnails) const;  // n x outputs
  size_t parameterCount() const;
  const CnnOptions& options() const { return options_; }

  void write(cv::FileStorage& fs) const;
  void read(const cv::FileNode& node);  // throws when the stored shape is not this network's

  // For tests: all parameters as one vector, and the mean loss and its gradient on a batch.
  std::vector<float> parameters() const;
  void setParameters(const std::vector<float>& values);
  double lossAndGradient(const std::vector<cv::Mat>& thumbnails, const cv::Mat& targets, std::vector<float>* gradient) const;

 private:
  struct Stage {
    int in_channels, out_channels, height, width;  // input size of the stage
  };
  struct Cache;
  Eigen::VectorXf forward(const cv::Mat& thumbnail, Cache* cache) const;
  void backward(const Cache& cache, const Eigen::VectorXf& d_output, std::vector<Matrix>* grads) const;
  void initialise();

  CnnOptions options_;
  int outputs_;
  std::vector<Stage> stages_;
  int flat_ = 0;  // features after the last stage
  // Per stage: weights (out, in * 9), bias (out, 1); then hidden (hidden, flat), bias,
  // output (outputs, hidden), bias.
  std::vector<Matrix> params_;
};

}  // namespace cairn::markers
