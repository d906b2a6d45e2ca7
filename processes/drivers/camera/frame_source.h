#pragma once

// Where camera frames come from: a V4L2 device (index or /dev/videoN), a video file or
// an image-sequence pattern ("dir/frame_%04d.png"), all through OpenCV VideoCapture, or
// a folder of images read in name order. A source that fails is reopened with back-off.

#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include "core/options.h"
#include "core/time.h"
#include "drivers/device_link.h"

namespace cairn::drivers {

struct CameraOptions {
  std::string source = "0";    // device index, /dev/videoN, a file, a %d pattern or a folder
  double rate_hz = 10.0;       // frames asked per second (a device may deliver fewer)
  bool loop = true;            // files and folders: start over at the end
  int width_px = 0;            // devices: requested size (0 = the device's default)
  int height_px = 0;
  template <class V> void visit(V& v) {
    v("source", source);
    v("rate_hz", rate_hz, options::Range(0.1, 1000.0));
    v("loop", loop);
    v("width_px", width_px, options::Range(0, 100000));
    v("height_px", height_px, options::Range(0, 100000));
  }
};

class FrameSource {
 public:
  FrameSource(CameraOptions options, double reconnect_initial_s, double reconnect_max_s);
  // The next frame, or an empty Mat when none is available now (counted by the caller).
  cv::Mat next(Utime now);
  bool open() const { return open_; }
  int64_t reopens() const { return reopens_; }
  const std::string& lastError() const { return last_error_; }

 private:
  bool tryOpen();
  CameraOptions options_;
  Backoff backoff_;
  cv::VideoCapture capture_;
  std::vector<std::string> folder_files_;
  size_t folder_index_ = 0;
  bool is_folder_ = false, is_device_ = false, open_ = false;
  Utime next_attempt_ = 0;
  int64_t reopens_ = 0;
  std::string last_error_;
};

}  // namespace cairn::drivers
