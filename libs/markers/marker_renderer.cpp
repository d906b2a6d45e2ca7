#include "markers/marker_renderer.h"

#include <algorithm>
#include <cmath>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "markers/aruco_dictionary.h"

namespace cairn::markers {
namespace {

bool insideImage(const cv::Point2d& p, const cv::Size& size) {
  return std::isfinite(p.x) && std::isfinite(p.y) && p.x >= 0 && p.y >= 0 && p.x < size.width && p.y < size.height;
}

}  // namespace

MarkerRenderer::MarkerRenderer(const FieldLayout& layout, const CameraModel& camera, RenderOptions options)
    : layout_(layout), camera_(camera), options_(options), dictionary_(makeDictionary(layout.options().dictionary)) {
  // For every pixel of the distorted output, where it samples the ideal pinhole image.
  const cv::Size size = camera_.size();
  std::vector<cv::Point2f> pixels;
  pixels.reserve(size.area());
  for (int r = 0; r < size.height; ++r) {
    for (int c = 0; c < size.width; ++c) pixels.emplace_back(static_cast<float>(c), static_cast<float>(r));
  }
  std::vector<cv::Point2f> ideal;
  cv::undistortPoints(pixels, ideal, camera_.K(), camera_.distortion(), cv::noArray(), camera_.K());
  map_x_.create(size, CV_32F);
  map_y_.create(size, CV_32F);
  for (int r = 0, i = 0; r < size.height; ++r) {
    for (int c = 0; c < size.width; ++c, ++i) {
      map_x_.at<float>(r, c) = ideal[static_cast<size_t>(i)].x;
      map_y_.at<float>(r, c) = ideal[static_cast<size_t>(i)].y;
    }
  }
}

void MarkerRenderer::drawMarker(const MarkerSpec& marker, const Eigen::Isometry3d& T_camera_field, cv::Mat* ideal) const {
  const double half_outer = marker.size_m * (0.5 + options_.quiet_zone_fraction);
  const auto corners = layout_.cornersInField(marker, half_outer);
  const cv::Matx33d& K = camera_.K();
  std::vector<cv::Point2f> image_quad;
  for (const auto& corner : corners) {
    const Eigen::Vector3d p = T_camera_field * corner;
    if (p.z() < options_.near_clip_m) return;
    image_quad.emplace_back(static_cast<float>(K(0, 0) * p.x() / p.z() + K(0, 2)),
                            static_cast<float>(K(1, 1) * p.y() / p.z() + K(1, 2)));
  }
  // Back faces are not drawn: the quad's winding flips when seen from behind.
  const cv::Point2f a = image_quad[1] - image_quad[0], b = image_quad[3] - image_quad[0];
  if (a.x * b.y - a.y * b.x <= 0.0f) return;
  const cv::Rect roi = cv::boundingRect(image_quad) & cv::Rect(0, 0, ideal->cols, ideal->rows);
  if (roi.area() <= 0) return;

  // Texture about as fine as the marker appears, so bilinear sampling does not alias.
  const double span = std::max(cv::norm(image_quad[2] - image_quad[0]), cv::norm(image_quad[3] - image_quad[1]));
  const int bits = dictionary_->markerSize + 2;
  const int cell = std::clamp(static_cast<int>(span / (bits * (1.0 + 2.0 * options_.quiet_zone_fraction))), 1, 64);
  const int marker_px = bits * cell;
  const int margin_px = static_cast<int>(std::lround(marker_px * options_.quiet_zone_fraction));
  cv::Mat code;
  cv::aruco::drawMarker(dictionary_, marker.id, marker_px, code, 1);
  cv::Mat texture(marker_px + 2 * margin_px, marker_px + 2 * margin_px, CV_8U, cv::Scalar(255));
  code.copyTo(texture(cv::Rect(margin_px, margin_px, marker_px, marker_px)));

  // Pixel centres sit on integers, so the texture's outer edges are half a pixel out.
  const float lo = -0.5f, hi = static_cast<float>(texture.cols) - 0.5f;
  const std::vector<cv::Point2f> texture_quad = {{lo, lo}, {hi, lo}, {hi, hi}, {lo, hi}};
  for (auto& p : image_quad) p -= cv::Point2f(static_cast<float>(roi.x), static_cast<float>(roi.y));
  const cv::Mat H = cv::getPerspectiveTransform(texture_quad, image_quad);
  cv::Mat warped, mask;
  cv::warpPerspective(texture, warped, H, roi.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::warpPerspective(cv::Mat(texture.size(), CV_8U, cv::Scalar(255)), mask, H, roi.size(), cv::INTER_LINEAR,
                      cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::Mat target = (*ideal)(roi);
  for (int r = 0; r < roi.height; ++r) {
    uint8_t* out = target.ptr<uint8_t>(r);
    const uint8_t* w = warped.ptr<uint8_t>(r);
    const uint8_t* m = mask.ptr<uint8_t>(r);
    for (int c = 0; c < roi.width; ++c) out[c] = static_cast<uint8_t>((out[c] * (255 - m[c]) + w[c] * m[c] + 127) / 255);
  }
}

cv::Mat MarkerRenderer::render(const Pose2& T_field_base, const ImageEffects& effects, uint64_t seed,
                               std::vector<RenderedMarker>* visible) const {
  const Eigen::Isometry3d T_camera_field = camera_.T_field_camera(T_field_base).inverse();
  // Far markers first, so that nearer ones cover them.
  std::vector<std::pair<double, const MarkerSpec*>> order;
  for (const auto& marker : layout_.markers()) {
    const Eigen::Vector3d p = T_camera_field * Eigen::Vector3d(marker.x_m, marker.y_m, marker.z_m);
    order.emplace_back(-p.norm(), &marker);
  }
  std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });

  cv::Mat ideal(camera_.size(), CV_8U, cv::Scalar(options_.background_grey));
  for (const auto& [depth, marker] : order) drawMarker(*marker, T_camera_field, &ideal);
  cv::Mat image;
  cv::remap(ideal, image, map_x_, map_y_, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(options_.background_grey));

  std::vector<cv::Point2f> centers;
  if (visible) visible->clear();
  for (const auto& [depth, marker] : order) {
    const auto corners = layout_.cornersInField(*marker);
    std::vector<Eigen::Vector3d> p_camera;
    for (const auto& corner : corners) p_camera.push_back(T_camera_field * corner);
    const auto pixels = camera_.project(p_camera);
    if (!std::all_of(pixels.begin(), pixels.end(), [&](const cv::Point2d& p) { return insideImage(p, camera_.size()); }))
      continue;
    const cv::Point2d a = pixels[1] - pixels[0], b = pixels[3] - pixels[0];
    if (a.x * b.y - a.y * b.x <= 0.0) continue;
    centers.emplace_back(static_cast<float>((pixels[0].x + pixels[2].x) / 2), static_cast<float>((pixels[0].y + pixels[2].y) / 2));
    if (visible) visible->push_back({marker->id, {pixels[0], pixels[1], pixels[2], pixels[3]}});
  }
  applyEffects(effects, seed, centers, &image);
  return image;
}

}  // namespace cairn::markers
