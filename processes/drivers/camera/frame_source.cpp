#include "frame_source.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>

namespace cairn::drivers {

FrameSource::FrameSource(CameraOptions options, double reconnect_initial_s, double reconnect_max_s)
    : options_(std::move(options)), backoff_(reconnect_initial_s, reconnect_max_s) {
  is_folder_ = std::filesystem::is_directory(options_.source);
  is_device_ = options_.source.rfind("/dev/", 0) == 0 ||
               (!options_.source.empty() &&
                std::all_of(options_.source.begin(), options_.source.end(), [](char c) { return std::isdigit(c); }));
}

bool FrameSource::tryOpen() {
  if (is_folder_) {
    folder_files_.clear();
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(options_.source, ec)) {
      if (entry.is_regular_file()) folder_files_.push_back(entry.path().string());
    }
    std::sort(folder_files_.begin(), folder_files_.end());
    folder_index_ = 0;
    if (folder_files_.empty()) last_error_ = options_.source + ": no images";
    return !folder_files_.empty();
  }
  const bool index = is_device_ && options_.source.rfind("/dev/", 0) != 0;
  const bool ok = index ? capture_.open(std::stoi(options_.source)) : capture_.open(options_.source);
  if (!ok) {
    last_error_ = options_.source + ": VideoCapture cannot open it";
    return false;
  }
  if (options_.width_px > 0) capture_.set(cv::CAP_PROP_FRAME_WIDTH, options_.width_px);
  if (options_.height_px > 0) capture_.set(cv::CAP_PROP_FRAME_HEIGHT, options_.height_px);
  return true;
}

cv::Mat FrameSource::next(Utime now) {
  if (!open_) {
    if (now < next_attempt_) return {};
    open_ = tryOpen();
    if (!open_) {
      next_attempt_ = now + secondsToUtime(backoff_.next());
      return {};
    }
    ++reopens_;
    last_error_.clear();
  }
  cv::Mat frame;
  if (is_folder_) {
    if (folder_index_ >= folder_files_.size()) {
      if (!options_.loop) return {};
      folder_index_ = 0;
    }
    frame = cv::imread(folder_files_[folder_index_++], cv::IMREAD_UNCHANGED);
    if (frame.empty()) last_error_ = folder_files_[folder_index_ - 1] + ": not an image";
    return frame;
  }
  if (!capture_.read(frame) || frame.empty()) {
    capture_.release();
    open_ = false;  // the end of a file (loop: reopen at once) or a vanished device (back-off)
    if (options_.loop && !is_device_) next_attempt_ = now;
    else next_attempt_ = now + secondsToUtime(backoff_.next());
    last_error_ = options_.source + ": no frame";
    return {};
  }
  backoff_.reset();
  return frame;
}

}  // namespace cairn::drivers
