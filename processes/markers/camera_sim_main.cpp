// cairn-camera-sim: a simulated robot camera on the marker field, so the marker
// pipeline runs without hardware. It drives a closed loop (dataset.h's trajectory) and
// publishes rendered frames on CAMERA_IMAGE and the robot's true pose on GROUND_TRUTH;
// with --duration S -o OUT.lcmlog it writes a log as fast as the CPU allows.

#include <cmath>
#include <memory>

#include "bus/runtime.h"
#include "marker_messages.h"
#include "marker_process_options.h"

int main(int argc, char** argv) {
  using namespace cairn::markers;
  return cairn::bus::runProcess(argc, argv, "camera_sim", [](cairn::bus::Runtime& rt) {
    const auto options = rt.loadOptions<CameraSimOptions>();
    auto setup = std::make_shared<Setup>(makeSetup(options.setup, rt.flags().config_path));
    auto renderer = std::make_shared<MarkerRenderer>(*setup->layout, *setup->camera, setup->render);
    const int frames_per_loop = std::max(1, static_cast<int>(std::lround(options.loop_period_s * options.rate_hz)));
    const auto loop = trajectoryPoses(options.region, frames_per_loop);
    auto frame = std::make_shared<int64_t>(0);
    rt.every(1.0 / options.rate_hz, [&rt, options, setup, renderer, loop, frame] {
      const cairn::Pose2& truth = loop[static_cast<size_t>(*frame % static_cast<int64_t>(loop.size()))];
      const cv::Mat image = renderer->render(truth, options.effects, static_cast<uint64_t>(options.seed) * 1'000'003ULL +
                                                                        static_cast<uint64_t>(*frame));
      ++*frame;
      const cairn::Utime now = rt.now();  // one stamp for the image and its truth
      rt.bus().publish(options.image_out, toImageMsg(now, image, options.encoding, options.frame_id));
      LocalizationResult exact;
      exact.T_field_base = truth;
      exact.covariance.setZero();
      rt.bus().publish(options.truth_out, toPoseMsg(now, exact, "map", "base_link"));
      rt.setState("frame " + std::to_string(*frame));
    });
  });
}
