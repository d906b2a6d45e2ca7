#include "markers/dataset.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>

#include <yaml-cpp/yaml.h>

namespace cairn::markers {

std::vector<Pose2> gridPoses(const GridSpec& g) {
  std::vector<Pose2> poses;
  const int nx = static_cast<int>(std::floor((g.x_max_m - g.x_min_m) / g.step_m + 1e-9)) + 1;
  const int ny = static_cast<int>(std::floor((g.y_max_m - g.y_min_m) / g.step_m + 1e-9)) + 1;
  for (double heading : g.headings_rad) {
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) poses.emplace_back(g.x_min_m + i * g.step_m, g.y_min_m + j * g.step_m, heading);
    }
  }
  return poses;
}

std::vector<Pose2> trajectoryPoses(const GridSpec& r, int frames, const std::vector<double>& headings, double phase) {
  std::vector<Pose2> poses;
  const double cx = (r.x_min_m + r.x_max_m) / 2, cy = (r.y_min_m + r.y_max_m) / 2;
  const double ax = 0.45 * (r.x_max_m - r.x_min_m), ay = 0.45 * (r.y_max_m - r.y_min_m);
  for (int k = 0; k < frames; ++k) {
    const double t = 2.0 * M_PI * k / frames + 2.0 * M_PI * phase;
    const double x = cx + ax * std::sin(t), y = cy + ay * std::sin(2.0 * t);
    const double dx = ax * std::cos(t), dy = 2.0 * ay * std::cos(2.0 * t);
    const size_t part = headings.empty() ? 0 : static_cast<size_t>(k) * headings.size() / static_cast<size_t>(frames);
    poses.emplace_back(x, y, headings.empty() ? std::atan2(dy, dx) : headings[part]);
  }
  return poses;
}

std::vector<Frame> renderFrames(const std::vector<Pose2>& poses, const MarkerRenderer& renderer,
                                const MarkerDetector& detector, const ImageEffects& effects, uint64_t seed,
                                const CnnOptions* thumbnail) {
  std::vector<Frame> frames;
  frames.reserve(poses.size());
  for (size_t i = 0; i < poses.size(); ++i) {
    const cv::Mat image = renderer.render(poses[i], effects, seed * 1'000'003ULL + i);
    frames.push_back({poses[i], detector.detect(image), thumbnail ? cnnThumbnail(image, *thumbnail) : cv::Mat()});
  }
  return frames;
}

int markerSamples(const std::vector<Frame>& frames) {
  int samples = 0;
  for (const auto& frame : frames) {
    for (const auto& d : frame.detection.markers) samples += d.known && d.pose_valid ? 1 : 0;
  }
  return samples;
}

void writeDataset(const std::string& dir, DatasetManifest manifest, const std::vector<Frame>& frames) {
  std::filesystem::create_directories(dir);
  manifest.csv_file = manifest.name + ".csv";
  std::ofstream csv(std::filesystem::path(dir) / manifest.csv_file);
  csv << "frame,x_m,y_m,yaw_rad,id,rvec0,rvec1,rvec2,tvec0_m,tvec1_m,tvec2_m,"
         "c0x,c0y,c1x,c1y,c2x,c2y,c3x,c3y,reprojection_px,viewing_angle_rad\n";
  csv << std::setprecision(9);
  int samples = 0;
  for (size_t f = 0; f < frames.size(); ++f) {
    for (const auto& d : frames[f].detection.markers) {
      if (!d.known || !d.pose_valid) continue;
      ++samples;
      const Pose2& t = frames[f].truth;
      csv << f << ',' << t.x() << ',' << t.y() << ',' << t.yaw() << ',' << d.id;
      for (int k = 0; k < 3; ++k) csv << ',' << d.rvec_camera_marker[k];
      for (int k = 0; k < 3; ++k) csv << ',' << d.tvec_camera_marker_m[k];
      for (const auto& c : d.corners_px) csv << ',' << c.x << ',' << c.y;
      csv << ',' << d.reprojection_error_px << ',' << d.viewing_angle_rad << '\n';
    }
  }
  manifest.frames = static_cast<int>(frames.size());
  manifest.samples = samples;
  YAML::Node node;
  node["name"] = manifest.name;
  node["seed"] = manifest.seed;
  node["field_file"] = manifest.field_file;
  node["grid"] = options::Writer::toNode(manifest.grid);
  node["effects"] = options::Writer::toNode(manifest.effects);
  node["frames"] = manifest.frames;
  node["samples"] = manifest.samples;
  node["csv_file"] = manifest.csv_file;
  std::ofstream(std::filesystem::path(dir) / (manifest.name + ".manifest.yaml")) << node << '\n';
}

}  // namespace cairn::markers
