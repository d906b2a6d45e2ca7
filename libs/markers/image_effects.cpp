#include "markers/image_effects.h"

#include <cmath>
#include <random>

#include <opencv2/imgproc.hpp>

namespace cairn::markers {
namespace {

void exposure(const ImageEffects& e, std::mt19937_64& rng, cv::Mat* image) {
  std::uniform_real_distribution<double> jitter(-e.gain_jitter, e.gain_jitter);
  const double gain = std::max(0.01, e.gain + (e.gain_jitter > 0 ? jitter(rng) : 0.0));
  if (gain == 1.0 && e.offset == 0.0 && e.gamma == 1.0) return;
  cv::Mat lut(1, 256, CV_8U);
  for (int i = 0; i < 256; ++i) {
    const double v = std::clamp((i * gain + e.offset) / 255.0, 0.0, 1.0);
    lut.at<uint8_t>(i) = cv::saturate_cast<uint8_t>(255.0 * std::pow(v, e.gamma));
  }
  cv::LUT(*image, lut, *image);
}

void motionBlur(double length_px, std::mt19937_64& rng, cv::Mat* image) {
  const int size = static_cast<int>(std::ceil(length_px)) | 1;
  cv::Mat kernel = cv::Mat::zeros(size, size, CV_32F);
  const double angle = std::uniform_real_distribution<double>(0.0, CV_PI)(rng);
  const cv::Point2d c(size / 2.0, size / 2.0), d(std::cos(angle) * length_px / 2.0, std::sin(angle) * length_px / 2.0);
  cv::line(kernel, c - d, c + d, cv::Scalar(1.0), 1, cv::LINE_AA);
  const double sum = cv::sum(kernel)[0];
  if (sum <= 0.0) return;
  kernel /= sum;
  cv::filter2D(*image, *image, -1, kernel);
}

}  // namespace

void applyEffects(const ImageEffects& e, uint64_t seed, const std::vector<cv::Point2f>& targets, cv::Mat* image) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < e.occluders; ++i) {
    cv::Point center(static_cast<int>(unit(rng) * image->cols), static_cast<int>(unit(rng) * image->rows));
    if (!targets.empty()) {
      const cv::Point2f target = targets[static_cast<size_t>(unit(rng) * targets.size()) % targets.size()];
      const double angle = unit(rng) * 2.0 * CV_PI, reach = e.occluder_radius_px * 1.2;
      center = cv::Point(static_cast<int>(target.x + reach * std::cos(angle)), static_cast<int>(target.y + reach * std::sin(angle)));
    }
    const int radius = static_cast<int>(e.occluder_radius_px * (0.5 + unit(rng)));
    cv::circle(*image, center, radius, cv::Scalar(unit(rng) < 0.5 ? 30 : 220), cv::FILLED, cv::LINE_AA);
  }
  exposure(e, rng, image);
  if (e.blur_sigma_px > 0.0) cv::GaussianBlur(*image, *image, cv::Size(0, 0), e.blur_sigma_px);
  if (e.motion_blur_px >= 1.0) motionBlur(e.motion_blur_px, rng, image);
  if (e.noise_sigma > 0.0) {
    cv::Mat noise(image->size(), CV_16S);
    cv::RNG cv_rng(rng());
    cv_rng.fill(noise, cv::RNG::NORMAL, 0.0, e.noise_sigma);
    cv::Mat wide;
    image->convertTo(wide, CV_16S);
    wide += noise;
    wide.convertTo(*image, CV_8U);
  }
  if (e.salt_pepper_fraction > 0.0) {
    const int n = static_cast<int>(e.salt_pepper_fraction * image->total());
    for (int i = 0; i < n; ++i) {
      const int r = static_cast<int>(unit(rng) * image->rows), c = static_cast<int>(unit(rng) * image->cols);
      image->at<uint8_t>(std::min(r, image->rows - 1), std::min(c, image->cols - 1)) = unit(rng) < 0.5 ? 0 : 255;
    }
  }
}

}  // namespace cairn::markers
