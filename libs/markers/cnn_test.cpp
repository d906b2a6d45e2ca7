// The CNN's gradient against numerical differences, and a few epochs of training that
// lower its loss.

#include <cmath>
#include <random>

#include "markers/cnn.h"
#include "testing/catch.h"

namespace cairn::markers {
namespace {

CnnOptions tiny() {
  CnnOptions o;
  o.input_width = 12;
  o.input_height = 8;
  o.channels = {3, 4};
  o.hidden = 5;
  o.batch = 4;
  o.learning_rate = 3e-3;
  o.seed = 7;
  return o;
}

// Bright squares whose position the targets give.
void squares(int n, uint64_t seed, const CnnOptions& o, std::vector<cv::Mat>* images, cv::Mat* targets) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> px(0, o.input_width - 4), py(0, o.input_height - 4);
  targets->create(n, 2, CV_32F);
  for (int i = 0; i < n; ++i) {
    cv::Mat image(o.input_height, o.input_width, CV_8U, cv::Scalar(40));
    const int x = px(rng), y = py(rng);
    image(cv::Rect(x, y, 4, 4)).setTo(220);
    images->push_back(image);
    targets->at<float>(i, 0) = 1.6f * x / (o.input_width - 4) - 0.8f;
    targets->at<float>(i, 1) = 1.6f * y / (o.input_height - 4) - 0.8f;
  }
}

}  // namespace

TEST_CASE("the CNN's gradient matches central differences") {
  const CnnOptions o = tiny();
  Cnn cnn(o, 2);
  std::vector<cv::Mat> images;
  cv::Mat targets;
  squares(3, 1, o, &images, &targets);
  std::vector<float> gradient;
  cnn.lossAndGradient(images, targets, &gradient);
  std::vector<float> p = cnn.parameters();
  REQUIRE(gradient.size() == p.size());
  REQUIRE(p.size() == cnn.parameterCount());
  std::mt19937_64 rng(3);
  int checked = 0;
  auto central = [&](size_t i, float h) {
    const float saved = p[i];
    p[i] = saved + h;
    cnn.setParameters(p);
    const double up = cnn.lossAndGradient(images, targets, nullptr);
    p[i] = saved - h;
    cnn.setParameters(p);
    const double down = cnn.lossAndGradient(images, targets, nullptr);
    p[i] = saved;
    cnn.setParameters(p);
    return (up - down) / (2.0 * h);
  };
  for (int trial = 0; trial < 60; ++trial) {
    const size_t i = std::uniform_int_distribution<size_t>(0, p.size() - 1)(rng);
    const double coarse = central(i, 4e-3f), fine = central(i, 2e-3f);
    // Where a step crosses a ReLU kink or switches a max-pool, the two steps disagree: no derivative to compare.
    if (std::abs(coarse - fine) > 0.02 * std::abs(fine) + 1e-4) continue;
    if (std::abs(fine) < 1e-4 && std::abs(gradient[i]) < 1e-4) continue;
    CHECK(gradient[i] == Approx(fine).margin(5e-4).epsilon(0.02));
    ++checked;
  }
  CHECK(checked > 20);
}

TEST_CASE("a few epochs of training lower the CNN's loss, deterministically, and it reads back") {
  CnnOptions o = tiny();
  o.epochs = 15;
  std::vector<cv::Mat> images;
  cv::Mat targets;
  squares(64, 2, o, &images, &targets);
  Cnn cnn(o, 2);
  const auto losses = cnn.train(images, targets);
  REQUIRE(losses.size() == 15);
  CHECK(losses.back() < 0.5 * losses.front());
  Cnn again(o, 2);
  CHECK(again.train(images, targets) == losses);

  cv::FileStorage out(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  out << "cnn" << "{";
  cnn.write(out);
  out << "}";
  cv::FileStorage in(out.releaseAndGetString(), cv::FileStorage::READ | cv::FileStorage::MEMORY);
  Cnn read(o, 2);
  read.read(in["cnn"]);
  CHECK(cv::norm(read.predict(images), cnn.predict(images), cv::NORM_INF) == 0.0);
  CnnOptions other = o;
  other.hidden = 6;
  Cnn wrong(other, 2);
  CHECK_THROWS(wrong.read(in["cnn"]));
}

TEST_CASE("CNN options refuse shapes the network cannot have") {
  CnnOptions o = tiny();
  std::string error;
  CHECK(o.isValid(&error));
  o.channels = {4, 4, 4, 4};  // 8 px high pooled four times
  CHECK(!o.isValid(&error));
  o.channels = {};
  CHECK(!o.isValid(&error));
  CHECK_THROWS(Cnn(o, 2));
}

}  // namespace cairn::markers
