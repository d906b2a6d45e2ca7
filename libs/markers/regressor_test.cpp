// Every learner of the study on a smooth function it can fit in a second, and each one
// back from its written form with the same predictions.

#include <cmath>
#include <filesystem>
#include <random>

#include "markers/regressor.h"
#include "testing/catch.h"

namespace cairn::markers {
namespace {

// Two outputs of three inputs, scaled into [-0.8, 0.8] as the learned models do.
void smoothData(int n, uint64_t seed, cv::Mat* x, cv::Mat* y) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  x->create(n, 3, CV_32F);
  y->create(n, 2, CV_32F);
  for (int r = 0; r < n; ++r) {
    const float a = u(rng), b = u(rng), c = u(rng);
    x->at<float>(r, 0) = a, x->at<float>(r, 1) = b, x->at<float>(r, 2) = c;
    y->at<float>(r, 0) = 0.4f * std::sin(2.0f * a) + 0.3f * b;
    y->at<float>(r, 1) = 0.5f * a * c - 0.2f * b;
  }
}

double mae(const cv::Mat& a, const cv::Mat& b) { return cv::norm(a, b, cv::NORM_L1) / static_cast<double>(a.total()); }

}  // namespace

TEST_CASE("each learner beats predicting the mean on held-out samples and reads back identically") {
  cv::Mat x, y, xt, yt;
  smoothData(400, 1, &x, &y);
  smoothData(100, 2, &xt, &yt);
  cv::Mat mean_prediction(yt.rows, yt.cols, CV_32F);
  for (int c = 0; c < y.cols; ++c) mean_prediction.col(c).setTo(cv::mean(y.col(c))[0]);
  const double baseline = mae(yt, mean_prediction);

  for (const std::string kind : {"mlp", "rf", "svm", "knn", "gb"}) {
    INFO(kind);
    RegressorOptions options;
    options.kind = kind;
    options.mlp = {1, 16, 500, 1e8};
    options.rf.trees = 30;
    options.svm = {10.0, 0.5, 0.01};
    options.gb.rounds = 60;
    auto model = makeRegressor(options);
    CHECK(!model->trained());
    model->train(x, y);
    REQUIRE(model->trained());
    CHECK(model->kind() == kind);
    const cv::Mat predicted = model->predict(xt);
    REQUIRE(predicted.rows == yt.rows);
    REQUIRE(predicted.cols == yt.cols);
    CHECK(mae(yt, predicted) < 0.5 * baseline);

    const std::string path = (std::filesystem::temp_directory_path() / ("cairn_regressor_test_" + kind + ".yml")).string();
    {
      cv::FileStorage fs(path, cv::FileStorage::WRITE);
      fs << "learner" << "{";
      model->write(fs);
      fs << "}";
    }
    auto again = makeRegressor(options);
    cv::FileStorage fs(path, cv::FileStorage::READ);
    again->read(fs["learner"]);
    CHECK(mae(again->predict(xt), predicted) < 1e-6);
    std::filesystem::remove(path);
  }
}

TEST_CASE("a learner refuses a stored model that is not its own") {
  const std::string path = (std::filesystem::temp_directory_path() / "cairn_regressor_test_empty.yml").string();
  {
    cv::FileStorage fs(path, cv::FileStorage::WRITE);
    fs << "learner" << "{" << "outputs" << 2 << "}";
  }
  cv::FileStorage fs(path, cv::FileStorage::READ);
  for (const std::string kind : {"mlp", "rf", "svm", "knn", "gb"}) {
    INFO(kind);
    RegressorOptions options;
    options.kind = kind;
    CHECK_THROWS(makeRegressor(options)->read(fs["learner"]));
  }
  std::filesystem::remove(path);
}

}  // namespace cairn::markers
