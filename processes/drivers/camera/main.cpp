// cairn-camera-driver: frames from OpenCV VideoCapture (a device or a file sequence)
// or a folder of images -> CAMERA_IMAGE (image_t), for the marker detector. Frames that
// cannot be read are counted as dropped on CAMERA_IMAGE; the source is reopened with back-off.

#include <memory>

#include <opencv2/imgcodecs.hpp>
#include <spdlog/spdlog.h>

#include "bus/runtime.h"
#include "cairn/image_t.hpp"
#include "frame_source.h"

namespace {

struct CameraDriverOptions {
  cairn::drivers::CameraOptions camera;
  std::string channel = "CAMERA_IMAGE";
  std::string frame_id = "camera";
  std::string encoding = "raw";  // "raw" (mono8/bgr8 as captured), "jpeg" or "png"
  double latency_correction_s = 0.0;
  double reconnect_initial_s = 0.2;
  double reconnect_max_s = 5.0;
  template <class V> void visit(V& v) {
    v("camera", camera);
    v("channel", channel);
    v("frame_id", frame_id);
    v("encoding", encoding, cairn::options::OneOf{"raw", "jpeg", "png"});
    v("latency_correction_s", latency_correction_s, cairn::options::Range(-1.0, 10.0));
    v("reconnect_initial_s", reconnect_initial_s, cairn::options::Range(0.001, 60.0));
    v("reconnect_max_s", reconnect_max_s, cairn::options::Range(0.001, 600.0));
  }
};

// Returns false for pixel formats image_t has no name for (counted as dropped).
bool toMsg(const cv::Mat& frame, const CameraDriverOptions& o, cairn::Utime utime, cairn::image_t* msg) {
  msg->utime = utime;
  msg->frame_id = o.frame_id;
  msg->width_px = frame.cols;
  msg->height_px = frame.rows;
  if (o.encoding != "raw") {
    std::vector<uint8_t> bytes;
    if (!cv::imencode(o.encoding == "jpeg" ? ".jpg" : ".png", frame, bytes)) return false;
    msg->encoding = o.encoding;
    msg->row_stride_bytes = 0;
    msg->data = std::move(bytes);
  } else {
    if (frame.type() == CV_8UC1) msg->encoding = "mono8";
    else if (frame.type() == CV_8UC3) msg->encoding = "bgr8";
    else return false;
    const cv::Mat dense = frame.isContinuous() ? frame : frame.clone();
    msg->row_stride_bytes = static_cast<int32_t>(dense.step[0]);
    msg->data.assign(dense.datastart, dense.dataend);
  }
  msg->size_bytes = static_cast<int32_t>(msg->data.size());
  return true;
}

}  // namespace

// What --help says.
const cairn::bus::ProcessInfo kInfo{
    "camera-driver", "frames from a camera, a video or a folder of images",
    {},
    {"CAMERA_IMAGE"},
    cairn::bus::kLiveOnly};

int main(int argc, char** argv) {
  using namespace cairn;
  return bus::runProcess(argc, argv, kInfo, [](bus::Runtime& rt) {
    const auto options = rt.loadOptions<CameraDriverOptions>();
    auto source = std::make_shared<drivers::FrameSource>(options.camera, options.reconnect_initial_s,
                                                         options.reconnect_max_s);
    auto frames = std::make_shared<int64_t>(0);
    rt.every(1.0 / options.camera.rate_hz, [&rt, options, source, frames] {
      const bool was_open = source->open();
      const cv::Mat frame = source->next(rt.now());
      const Utime received = rt.now();
      if (frame.empty()) {
        if (was_open) rt.bus().countDropped(options.channel, source->lastError());
        rt.setState("waiting for " + options.camera.source + ": " + source->lastError());
        return;
      }
      image_t msg;
      if (!toMsg(frame, options, received - secondsToUtime(options.latency_correction_s), &msg)) {
        rt.bus().countDropped(options.channel, "pixel format without an image_t encoding");
        return;
      }
      rt.bus().publish(options.channel, msg);
      rt.setState(fmt::format("streaming {} ({}x{} {}), {} frames, {} opens", options.camera.source, frame.cols,
                              frame.rows, msg.encoding, ++*frames, source->reopens()));
    });
  });
}
