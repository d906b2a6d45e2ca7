#include "markers/regressor.h"

#include <algorithm>
#include <stdexcept>

#include <opencv2/ml.hpp>

namespace cairn::markers {
namespace {

using cv::ml::ROW_SAMPLE;
using cv::ml::TrainData;

cv::Ptr<TrainData> trainData(const cv::Mat& inputs, const cv::Mat& responses) {
  return TrainData::create(inputs, ROW_SAMPLE, responses.clone());
}

std::string key(const std::string& stem, int i) { return stem + "_" + std::to_string(i); }

template <class Model> void writeModel(cv::FileStorage& fs, const std::string& name, const Model& model) {
  fs << name << "{";
  model->write(fs);
  fs << "}";
}

template <class Model> cv::Ptr<Model> readModel(const cv::FileNode& node, const std::string& name) {
  const cv::FileNode child = node[name];
  if (child.empty()) throw std::runtime_error("model has no '" + name + "'");
  cv::Ptr<Model> model = cv::Algorithm::read<Model>(child);
  if (!model || !model->isTrained()) throw std::runtime_error("'" + name + "' does not hold a trained model");
  return model;
}

int readInt(const cv::FileNode& node, const std::string& name) {
  if (node[name].empty()) throw std::runtime_error("model has no '" + name + "'");
  return static_cast<int>(node[name]);
}

class MlpRegressor : public Regressor {
 public:
  explicit MlpRegressor(MlpOptions options) : options_(options) {}
  std::string kind() const override { return "mlp"; }
  void train(const cv::Mat& inputs, const cv::Mat& targets) override {
    std::vector<int> sizes = {inputs.cols};
    for (int l = 0; l < options_.hidden_layers; ++l) sizes.push_back(options_.neurons);
    sizes.push_back(targets.cols);
    double weights = 0.0;
    for (size_t l = 1; l < sizes.size(); ++l) weights += static_cast<double>(sizes[l - 1] + 1) * sizes[l];
    const double budget_epochs = options_.budget_madds / (weights * std::max(inputs.rows, 1));
    const int epochs = static_cast<int>(std::clamp(budget_epochs, 1.0, static_cast<double>(options_.max_epochs)));
    // A network too large for one epoch over every sample sees an even subset once, so
    // that the budget still bounds it.
    cv::Mat x = inputs, y = targets;
    if (budget_epochs < 1.0) {
      const int step = static_cast<int>(std::ceil(1.0 / budget_epochs));
      x = cv::Mat(0, inputs.cols, CV_32F);
      y = cv::Mat(0, targets.cols, CV_32F);
      for (int r = 0; r < inputs.rows; r += step) {
        x.push_back(inputs.row(r));
        y.push_back(targets.row(r));
      }
    }
    net_ = cv::ml::ANN_MLP::create();
    net_->setLayerSizes(sizes);
    if (options_.train_method == "backprop") {
      net_->setTrainMethod(cv::ml::ANN_MLP::BACKPROP, 0.01, 0.1);
    } else {
      net_->setTrainMethod(cv::ml::ANN_MLP::RPROP);
    }
    net_->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER, epochs, 0.0));
    net_->setActivationFunction(cv::ml::ANN_MLP::SIGMOID_SYM, 1.0, 1.0);
    net_->train(trainData(x, y), cv::ml::ANN_MLP::NO_INPUT_SCALE | cv::ml::ANN_MLP::NO_OUTPUT_SCALE);
  }
  bool trained() const override { return net_ && net_->isTrained(); }
  cv::Mat predict(const cv::Mat& inputs) const override {
    cv::Mat out;
    net_->predict(inputs, out);
    return out;
  }
  void write(cv::FileStorage& fs) const override { writeModel(fs, "net", net_); }
  void read(const cv::FileNode& node) override { net_ = readModel<cv::ml::ANN_MLP>(node, "net"); }

 private:
  MlpOptions options_;
  cv::Ptr<cv::ml::ANN_MLP> net_;
};

// One single-output OpenCV model per target column.
template <class Model> class PerOutput : public Regressor {
 public:
  bool trained() const override { return !models_.empty(); }
  void write(cv::FileStorage& fs) const override {
    fs << "outputs" << static_cast<int>(models_.size());
    for (size_t i = 0; i < models_.size(); ++i) writeModel(fs, key("output", static_cast<int>(i)), models_[i]);
  }
  void read(const cv::FileNode& node) override {
    models_.clear();
    const int outputs = readInt(node, "outputs");
    for (int i = 0; i < outputs; ++i) models_.push_back(readModel<Model>(node, key("output", i)));
  }
  cv::Mat predict(const cv::Mat& inputs) const override {
    cv::Mat out(inputs.rows, static_cast<int>(models_.size()), CV_32F);
    for (size_t i = 0; i < models_.size(); ++i) {
      cv::Mat column;
      models_[i]->predict(inputs, column);
      column.reshape(1, inputs.rows).copyTo(out.col(static_cast<int>(i)));
    }
    return out;
  }

 protected:
  std::vector<cv::Ptr<Model>> models_;
};

class ForestRegressor : public PerOutput<cv::ml::RTrees> {
 public:
  explicit ForestRegressor(ForestOptions options) : options_(options) {}
  std::string kind() const override { return "rf"; }
  void train(const cv::Mat& inputs, const cv::Mat& targets) override {
    models_.clear();
    for (int c = 0; c < targets.cols; ++c) {
      auto forest = cv::ml::RTrees::create();
      forest->setMaxDepth(options_.max_depth);
      forest->setMinSampleCount(options_.min_samples);
      forest->setRegressionAccuracy(0.0f);
      forest->setUseSurrogates(false);
      forest->setCVFolds(0);
      forest->setActiveVarCount(std::max(1, inputs.cols / 3));  // Breiman's default for regression
      forest->setCalculateVarImportance(false);
      forest->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER, options_.trees, 0.0));
      forest->train(trainData(inputs, targets.col(c)));
      models_.push_back(forest);
    }
  }

 private:
  ForestOptions options_;
};

class SvmRegressor : public PerOutput<cv::ml::SVM> {
 public:
  explicit SvmRegressor(SvmOptions options) : options_(options) {}
  std::string kind() const override { return "svm"; }
  void train(const cv::Mat& inputs, const cv::Mat& targets) override {
    models_.clear();
    for (int c = 0; c < targets.cols; ++c) {
      auto svm = cv::ml::SVM::create();
      svm->setType(cv::ml::SVM::EPS_SVR);
      svm->setKernel(cv::ml::SVM::RBF);
      svm->setC(options_.c);
      svm->setGamma(options_.gamma);
      svm->setP(options_.epsilon);
      svm->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 100000, 1e-4));
      svm->train(trainData(inputs, targets.col(c)));
      models_.push_back(svm);
    }
  }

 private:
  SvmOptions options_;
};

// KNearest finds the neighbours (its "responses" are the training rows' indices); their
// target rows are averaged here, so one search serves every output.
class KnnRegressor : public Regressor {
 public:
  explicit KnnRegressor(KnnOptions options) : options_(options) {}
  std::string kind() const override { return "knn"; }
  void train(const cv::Mat& inputs, const cv::Mat& targets) override {
    cv::Mat index(inputs.rows, 1, CV_32F);
    for (int r = 0; r < inputs.rows; ++r) index.at<float>(r) = static_cast<float>(r);
    knn_ = cv::ml::KNearest::create();
    knn_->setIsClassifier(false);
    knn_->setDefaultK(options_.k);
    knn_->train(trainData(inputs, index));
    targets_ = targets.clone();
  }
  bool trained() const override { return knn_ && !targets_.empty(); }
  cv::Mat predict(const cv::Mat& inputs) const override {
    const int k = std::min(options_.k, targets_.rows);
    cv::Mat results, neighbours, distances;
    knn_->findNearest(inputs, k, results, neighbours, distances);
    cv::Mat out = cv::Mat::zeros(inputs.rows, targets_.cols, CV_32F);
    for (int r = 0; r < inputs.rows; ++r) {
      double total = 0.0;
      for (int j = 0; j < k; ++j) {
        const int row = static_cast<int>(neighbours.at<float>(r, j));
        // distances are squared; an exact match takes all the weight.
        const double w = options_.distance_weighted ? 1.0 / (std::sqrt(distances.at<float>(r, j)) + 1e-6) : 1.0;
        out.row(r) += targets_.row(row) * w;
        total += w;
      }
      out.row(r) /= total;
    }
    return out;
  }
  void write(cv::FileStorage& fs) const override {
    writeModel(fs, "search", knn_);
    fs << "targets" << targets_;
  }
  void read(const cv::FileNode& node) override {
    knn_ = readModel<cv::ml::KNearest>(node, "search");
    node["targets"] >> targets_;
    if (targets_.empty() || targets_.type() != CV_32F) throw std::runtime_error("k-NN model has no targets");
  }

 private:
  KnnOptions options_;
  cv::Ptr<cv::ml::KNearest> knn_;
  cv::Mat targets_;
};

// Friedman's gradient boosting on the squared loss: each round fits a regression tree
// to the residuals and adds it, shrunk by the learning rate.
class BoostingRegressor : public Regressor {
 public:
  explicit BoostingRegressor(BoostingOptions options) : options_(options) {}
  std::string kind() const override { return "gb"; }
  void train(const cv::Mat& inputs, const cv::Mat& targets) override {
    trees_.assign(static_cast<size_t>(targets.cols), {});
    base_.create(1, targets.cols, CV_32F);
    for (int c = 0; c < targets.cols; ++c) {
      base_.at<float>(c) = static_cast<float>(cv::mean(targets.col(c))[0]);
      cv::Mat fitted(targets.rows, 1, CV_32F, cv::Scalar(base_.at<float>(c)));
      for (int round = 0; round < options_.rounds; ++round) {
        const cv::Mat residual = targets.col(c) - fitted;
        auto tree = cv::ml::DTrees::create();
        tree->setMaxDepth(options_.max_depth);
        tree->setMinSampleCount(options_.min_samples);
        tree->setCVFolds(0);
        tree->setUseSurrogates(false);
        tree->setUse1SERule(false);
        tree->setTruncatePrunedTree(false);
        tree->setRegressionAccuracy(0.0f);
        tree->train(trainData(inputs, residual));
        cv::Mat step;
        tree->predict(inputs, step);
        fitted += step.reshape(1, targets.rows) * options_.learning_rate;
        trees_[static_cast<size_t>(c)].push_back(tree);
      }
    }
  }
  bool trained() const override { return !trees_.empty(); }
  cv::Mat predict(const cv::Mat& inputs) const override {
    cv::Mat out(inputs.rows, base_.cols, CV_32F);
    for (int c = 0; c < base_.cols; ++c) {
      cv::Mat column(inputs.rows, 1, CV_32F, cv::Scalar(base_.at<float>(c)));
      for (const auto& tree : trees_[static_cast<size_t>(c)]) {
        cv::Mat step;
        tree->predict(inputs, step);
        column += step.reshape(1, inputs.rows) * options_.learning_rate;
      }
      column.copyTo(out.col(c));
    }
    return out;
  }
  void write(cv::FileStorage& fs) const override {
    fs << "learning_rate" << options_.learning_rate << "base" << base_ << "rounds" << options_.rounds;
    for (size_t c = 0; c < trees_.size(); ++c) {
      for (size_t r = 0; r < trees_[c].size(); ++r) writeModel(fs, key(key("tree", int(c)), int(r)), trees_[c][r]);
    }
  }
  void read(const cv::FileNode& node) override {
    node["base"] >> base_;
    if (base_.empty() || node["learning_rate"].empty()) throw std::runtime_error("boosting model has no base or learning rate");
    options_.learning_rate = static_cast<double>(node["learning_rate"]);
    options_.rounds = readInt(node, "rounds");
    trees_.assign(static_cast<size_t>(base_.cols), {});
    for (int c = 0; c < base_.cols; ++c) {
      for (int r = 0; r < options_.rounds; ++r) trees_[size_t(c)].push_back(readModel<cv::ml::DTrees>(node, key(key("tree", c), r)));
    }
  }

 private:
  BoostingOptions options_;
  cv::Mat base_;  // 1 x outputs: the targets' means
  std::vector<std::vector<cv::Ptr<cv::ml::DTrees>>> trees_;  // per output, per round
};

}  // namespace

std::unique_ptr<Regressor> makeRegressor(const RegressorOptions& options) {
  if (options.kind == "mlp") return std::make_unique<MlpRegressor>(options.mlp);
  if (options.kind == "rf") return std::make_unique<ForestRegressor>(options.rf);
  if (options.kind == "svm") return std::make_unique<SvmRegressor>(options.svm);
  if (options.kind == "knn") return std::make_unique<KnnRegressor>(options.knn);
  if (options.kind == "gb") return std::make_unique<BoostingRegressor>(options.gb);
  throw std::invalid_argument("unknown regressor kind '" + options.kind + "'");
}

}  // namespace cairn::markers
