#pragma once

// Datasets from the simulated camera: robot poses on a grid (a step in x and y over a
// region, and a list of headings) or along a trajectory, each rendered with declared
// image effects from seed + frame index, detected, and kept as frames. Written as CSV
// (one row per detected marker) beside a manifest (YAML) that says how to make it again.

#include <cstdint>
#include <string>
#include <vector>

#include "core/options.h"
#include "core/pose2.h"
#include "markers/image_effects.h"
#include "markers/marker_detector.h"
#include "markers/marker_renderer.h"
#include "markers/cnn.h"

namespace cairn::markers {

struct GridSpec {
  double x_min_m = 0.6, x_max_m = 0.7;
  double y_min_m = 0.5, y_max_m = 0.6;
  double step_m = 0.01;
  std::vector<double> headings_rad = {0.0, 1.5708, 3.1416, -1.5708};
  template <class V> void visit(V& v) {
    v("x_min_m", x_min_m);
    v("x_max_m", x_max_m);
    v("y_min_m", y_min_m);
    v("y_max_m", y_max_m);
    v("step_m", step_m, options::Range(1e-4, 10.0));
    v("headings_rad", headings_rad);
  }
};

std::vector<Pose2> gridPoses(const GridSpec& grid);
// A closed smooth loop inside the grid's region (a Lissajous figure), heading along the
// path; or, with `headings` given, the loop in as many parts, each driven (holonomically)
// at one of them. `phase` (in turns) shifts where along the loop the frames fall.
std::vector<Pose2> trajectoryPoses(const GridSpec& region, int frames, const std::vector<double>& headings = {},
                                   double phase = 0.0);

struct Frame {
  Pose2 truth;
  DetectionResult detection;
  cv::Mat thumbnail;  // the CNN's input (cnnThumbnail), when asked for
};

// With `thumbnail`, each frame also keeps the CNN input of its image.
std::vector<Frame> renderFrames(const std::vector<Pose2>& poses, const MarkerRenderer& renderer,
                                const MarkerDetector& detector, const ImageEffects& effects, uint64_t seed,
                                const CnnOptions* thumbnail = nullptr);
// Detected known markers with a pose, over all frames.
int markerSamples(const std::vector<Frame>& frames);

struct DatasetManifest {
  std::string name;
  uint64_t seed = 0;
  GridSpec grid;
  ImageEffects effects;
  std::string field_file;
  int frames = 0;
  int samples = 0;
  std::string csv_file;
};

// Writes <dir>/<name>.csv and <dir>/<name>.manifest.yaml.
void writeDataset(const std::string& dir, DatasetManifest manifest, const std::vector<Frame>& frames);

}  // namespace cairn::markers
