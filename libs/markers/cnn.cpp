#include "markers/cnn.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace cairn::markers {
namespace {

using Matrix = Cnn::Matrix;

// Every (patch row, pixel) of 3x3 patches with zero padding: row c * 9 + (ky + 1) * 3 +
// (kx + 1), column y * width + x, and the input pixel it reads; padding is skipped.
template <class Visit> void forEachTap(int channels, int height, int width, Visit&& visit) {
  for (int c = 0; c < channels; ++c) {
    for (int ky = -1; ky <= 1; ++ky) {
      for (int kx = -1; kx <= 1; ++kx) {
        const int row = c * 9 + (ky + 1) * 3 + (kx + 1);
        for (int y = std::max(0, -ky); y < std::min(height, height - ky); ++y) {
          for (int x = std::max(0, -kx); x < std::min(width, width - kx); ++x) {
            visit(row, y * width + x, c, (y + ky) * width + x + kx);
          }
        }
      }
    }
  }
}

void im2col(const Matrix& in, int channels, int height, int width, Matrix* cols) {
  cols->setZero(channels * 9, height * width);
  forEachTap(channels, height, width, [&](int row, int col, int c, int at) { (*cols)(row, col) = in(c, at); });
}

void col2im(const Matrix& cols, int channels, int height, int width, Matrix* out) {
  out->setZero(channels, height * width);
  forEachTap(channels, height, width, [&](int row, int col, int c, int at) { (*out)(c, at) += cols(row, col); });
}

cv::Mat toCv(const Matrix& m) {
  cv::Mat out(static_cast<int>(m.rows()), static_cast<int>(m.cols()), CV_32F);
  std::copy(m.data(), m.data() + m.size(), out.ptr<float>());
  return out;
}

}  // namespace

bool CnnOptions::isValid(std::string* error) const {
  if (channels.empty() || channels.size() > 6) {
    *error = "channels: 1 to 6 convolution stages";
    return false;
  }
  for (int c : channels) {
    if (c < 1 || c > 256) {
      *error = "channels: each stage has 1 to 256 channels";
      return false;
    }
  }
  if ((input_width >> channels.size()) < 1 || (input_height >> channels.size()) < 1) {
    *error = "input_width, input_height: too small for " + std::to_string(channels.size()) + " 2x2 poolings";
    return false;
  }
  return true;
}

cv::Mat cnnThumbnail(const cv::Mat& grey, const CnnOptions& options) {
  cv::Mat single = grey;
  if (grey.channels() == 3) cv::cvtColor(grey, single, cv::COLOR_BGR2GRAY);
  if (single.depth() != CV_8U) single.convertTo(single, CV_8U);
  cv::Mat out;
  cv::resize(single, out, cv::Size(options.input_width, options.input_height), 0, 0, cv::INTER_AREA);
  return out;
}

struct Cnn::Cache {
  std::vector<Matrix> cols, act;
  std::vector<std::vector<int>> argmax;
  Eigen::VectorXf flat, hidden;
};

Cnn::Cnn(CnnOptions options, int outputs) : options_(std::move(options)), outputs_(outputs) {
  std::string error;
  if (!options_.isValid(&error)) throw std::invalid_argument("cnn: " + error);
  int in = 1, h = options_.input_height, w = options_.input_width;
  for (int c : options_.channels) {
    stages_.push_back({in, c, h, w});
    in = c;
    h /= 2;
    w /= 2;
  }
  flat_ = in * h * w;
  initialise();
}

void Cnn::initialise() {
  std::mt19937_64 rng(options_.seed);
  params_.clear();
  auto layer = [&](int out, int in) {
    std::normal_distribution<float> normal(0.0f, std::sqrt(2.0f / static_cast<float>(in)));
    Matrix weights(out, in);
    for (Eigen::Index i = 0; i < weights.size(); ++i) weights.data()[i] = normal(rng);
    params_.push_back(weights);
    params_.push_back(Matrix::Zero(out, 1));
  };
  for (const auto& s : stages_) layer(s.out_channels, s.in_channels * 9);
  layer(options_.hidden, flat_);
  layer(outputs_, options_.hidden);
}

size_t Cnn::parameterCount() const {
  size_t n = 0;
  for (const auto& p : params_) n += static_cast<size_t>(p.size());
  return n;
}

Eigen::VectorXf Cnn::forward(const cv::Mat& thumbnail, Cache* cache) const {
  if (thumbnail.rows != options_.input_height || thumbnail.cols != options_.input_width || thumbnail.type() != CV_8UC1) {
    throw std::invalid_argument("cnn: input must be an 8-bit thumbnail of the network's input size");
  }
  Matrix x(1, thumbnail.rows * thumbnail.cols);
  for (int r = 0; r < thumbnail.rows; ++r) {
    const uint8_t* row = thumbnail.ptr<uint8_t>(r);
    for (int c = 0; c < thumbnail.cols; ++c) x(0, r * thumbnail.cols + c) = row[c] / 255.0f - 0.5f;
  }
  const size_t S = stages_.size();
  cache->cols.resize(S);
  cache->act.resize(S);
  cache->argmax.resize(S);
  for (size_t s = 0; s < S; ++s) {
    const Stage& st = stages_[s];
    im2col(x, st.in_channels, st.height, st.width, &cache->cols[s]);
    Matrix pre = params_[2 * s] * cache->cols[s];
    pre.colwise() += params_[2 * s + 1].col(0);
    cache->act[s] = pre.cwiseMax(0.0f);
    const int ho = st.height / 2, wo = st.width / 2;
    Matrix pooled(st.out_channels, ho * wo);
    auto& argmax = cache->argmax[s];
    argmax.assign(static_cast<size_t>(st.out_channels * ho * wo), 0);
    for (int c = 0; c < st.out_channels; ++c) {
      for (int y = 0; y < ho; ++y) {
        for (int xo = 0; xo < wo; ++xo) {
          int best = (2 * y) * st.width + 2 * xo;
          for (int dy = 0; dy < 2; ++dy) {
            for (int dx = 0; dx < 2; ++dx) {
              const int i = (2 * y + dy) * st.width + 2 * xo + dx;
              if (cache->act[s](c, i) > cache->act[s](c, best)) best = i;
            }
          }
          pooled(c, y * wo + xo) = cache->act[s](c, best);
          argmax[static_cast<size_t>(c * ho * wo + y * wo + xo)] = best;
        }
      }
    }
    x = std::move(pooled);
  }
  cache->flat = Eigen::Map<const Eigen::VectorXf>(x.data(), x.size());
  cache->hidden = ((params_[2 * S] * cache->flat) + params_[2 * S + 1].col(0)).cwiseMax(0.0f);
  return params_[2 * S + 2] * cache->hidden + params_[2 * S + 3].col(0);
}

void Cnn::backward(const Cache& cache, const Eigen::VectorXf& d_output, std::vector<Matrix>* grads) const {
  auto& g = *grads;
  const size_t S = stages_.size();
  g[2 * S + 2].noalias() += d_output * cache.hidden.transpose();
  g[2 * S + 3].col(0) += d_output;
  const Eigen::VectorXf d_hidden =
      (params_[2 * S + 2].transpose() * d_output).cwiseProduct((cache.hidden.array() > 0.0f).cast<float>().matrix());
  g[2 * S].noalias() += d_hidden * cache.flat.transpose();
  g[2 * S + 1].col(0) += d_hidden;
  const Eigen::VectorXf d_flat = params_[2 * S].transpose() * d_hidden;
  const Stage& last = stages_.back();
  Matrix d = Eigen::Map<const Matrix>(d_flat.data(), last.out_channels, (last.height / 2) * (last.width / 2));
  for (size_t s = S; s-- > 0;) {
    const Stage& st = stages_[s];
    const int pooled = (st.height / 2) * (st.width / 2);
    Matrix d_pre = Matrix::Zero(st.out_channels, st.height * st.width);
    for (int c = 0; c < st.out_channels; ++c) {
      for (int i = 0; i < pooled; ++i) {
        const int at = cache.argmax[s][static_cast<size_t>(c * pooled + i)];
        if (cache.act[s](c, at) > 0.0f) d_pre(c, at) += d(c, i);
      }
    }
    g[2 * s].noalias() += d_pre * cache.cols[s].transpose();
    g[2 * s + 1].col(0) += d_pre.rowwise().sum();
    if (s == 0) break;
    const Matrix d_cols = params_[2 * s].transpose() * d_pre;
    col2im(d_cols, st.in_channels, st.height, st.width, &d);
  }
}

double Cnn::lossAndGradient(const std::vector<cv::Mat>& thumbnails, const cv::Mat& targets,
                            std::vector<float>* gradient) const {
  std::vector<Matrix> grads;
  for (const auto& p : params_) grads.push_back(Matrix::Zero(p.rows(), p.cols()));
  const float scale = 1.0f / static_cast<float>(thumbnails.size() * static_cast<size_t>(outputs_));
  double loss = 0.0;
  Cache cache;
  for (size_t i = 0; i < thumbnails.size(); ++i) {
    const Eigen::VectorXf y = forward(thumbnails[i], &cache);
    const Eigen::VectorXf error = y - Eigen::Map<const Eigen::VectorXf>(targets.ptr<float>(static_cast<int>(i)), outputs_);
    loss += error.squaredNorm() * scale;
    backward(cache, 2.0f * scale * error, &grads);
  }
  if (gradient) {
    gradient->clear();
    for (const auto& gm : grads) gradient->insert(gradient->end(), gm.data(), gm.data() + gm.size());
  }
  return loss;
}

std::vector<double> Cnn::train(const std::vector<cv::Mat>& thumbnails, const cv::Mat& targets) {
  if (thumbnails.empty() || targets.rows != static_cast<int>(thumbnails.size()) || targets.cols != outputs_) {
    throw std::invalid_argument("cnn: one target row of " + std::to_string(outputs_) + " per thumbnail");
  }
  std::vector<Matrix> m, v, grads;
  for (const auto& p : params_) {
    m.push_back(Matrix::Zero(p.rows(), p.cols()));
    v.push_back(Matrix::Zero(p.rows(), p.cols()));
    grads.push_back(Matrix::Zero(p.rows(), p.cols()));
  }
  const float beta1 = 0.9f, beta2 = 0.999f, eps = 1e-8f, lr = static_cast<float>(options_.learning_rate);
  std::vector<size_t> order(thumbnails.size());
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(options_.seed + 1);
  std::vector<double> losses;
  Cache cache;
  int step = 0;
  for (int epoch = 0; epoch < options_.epochs; ++epoch) {
    std::shuffle(order.begin(), order.end(), rng);
    double epoch_loss = 0.0;
    for (size_t start = 0; start < order.size(); start += static_cast<size_t>(options_.batch)) {
      const size_t end = std::min(order.size(), start + static_cast<size_t>(options_.batch));
      for (auto& gm : grads) gm.setZero();
      const float scale = 1.0f / static_cast<float>((end - start) * static_cast<size_t>(outputs_));
      for (size_t k = start; k < end; ++k) {
        const int i = static_cast<int>(order[k]);
        const Eigen::VectorXf error =
            forward(thumbnails[static_cast<size_t>(i)], &cache) - Eigen::Map<const Eigen::VectorXf>(targets.ptr<float>(i), outputs_);
        epoch_loss += error.squaredNorm() / outputs_;
        backward(cache, 2.0f * scale * error, &grads);
      }
      ++step;
      const float c1 = 1.0f - std::pow(beta1, static_cast<float>(step)), c2 = 1.0f - std::pow(beta2, static_cast<float>(step));
      for (size_t p = 0; p < params_.size(); ++p) {
        m[p] = beta1 * m[p] + (1.0f - beta1) * grads[p];
        v[p] = beta2 * v[p] + (1.0f - beta2) * grads[p].cwiseProduct(grads[p]);
        params_[p].array() -= lr * (m[p].array() / c1) / ((v[p].array() / c2).sqrt() + eps);
      }
    }
    losses.push_back(epoch_loss / static_cast<double>(order.size()));
  }
  return losses;
}

cv::Mat Cnn::predict(const std::vector<cv::Mat>& thumbnails) const {
  cv::Mat out(static_cast<int>(thumbnails.size()), outputs_, CV_32F);
  Cache cache;
  for (size_t i = 0; i < thumbnails.size(); ++i) {
    const Eigen::VectorXf y = forward(thumbnails[i], &cache);
    std::copy(y.data(), y.data() + outputs_, out.ptr<float>(static_cast<int>(i)));
  }
  return out;
}

std::vector<float> Cnn::parameters() const {
  std::vector<float> out;
  for (const auto& p : params_) out.insert(out.end(), p.data(), p.data() + p.size());
  return out;
}

void Cnn::setParameters(const std::vector<float>& values) {
  if (values.size() != parameterCount()) throw std::invalid_argument("cnn: wrong number of parameters");
  size_t at = 0;
  for (auto& p : params_) {
    std::copy(values.begin() + static_cast<long>(at), values.begin() + static_cast<long>(at + static_cast<size_t>(p.size())), p.data());
    at += static_cast<size_t>(p.size());
  }
}

void Cnn::write(cv::FileStorage& fs) const {
  fs << "layers" << static_cast<int>(params_.size());
  for (size_t p = 0; p < params_.size(); ++p) fs << "param_" + std::to_string(p) << toCv(params_[p]);
}

void Cnn::read(const cv::FileNode& node) {
  if (node["layers"].empty() || static_cast<int>(node["layers"]) != static_cast<int>(params_.size())) {
    throw std::runtime_error("cnn: the stored network has another number of layers");
  }
  for (size_t p = 0; p < params_.size(); ++p) {
    cv::Mat m;
    node["param_" + std::to_string(p)] >> m;
    if (m.type() != CV_32F || m.rows != params_[p].rows() || m.cols != params_[p].cols()) {
      throw std::runtime_error("cnn: stored parameter " + std::to_string(p) + " has another shape");
    }
    std::copy(m.ptr<float>(), m.ptr<float>() + m.total(), params_[p].data());
  }
}

}  // namespace cairn::markers
