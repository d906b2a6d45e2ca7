// cairn-camera-sim: a simulated robot camera on the marker field, so the marker
// pipeline runs without hardware. It drives a closed loop (dataset.h's trajectory) and
// publishes rendered frames on CAMERA_IMAGE, wheel odometry with declared errors on
// ODOM_WHEEL and the robot's true pose on GROUND_TRUTH (both at odometry_rate_hz);
// with --duration S -o OUT.lcmlog it writes a log as fast as the CPU allows.

#include <cmath>
#include <memory>

#include "bus/runtime.h"
#include "cairn/wheel_odometry_t.hpp"
#include "marker_messages.h"
#include "marker_process_options.h"

namespace {

using namespace cairn::markers;

struct CameraSim {
  CameraSimOptions options;
  Setup setup;
  std::unique_ptr<MarkerRenderer> renderer;
  std::vector<cairn::Pose2> loop;  // one pose per odometry tick
  OdometryModel odometry;
  int64_t tick = 0, frame = 0;
  cairn::Pose2 last_odometry;

  CameraSim(const CameraSimOptions& o, const std::string& config_path)
      : options(o), setup(makeSetup(o.setup, config_path)), odometry(o.odometry, static_cast<uint64_t>(o.seed)) {
    renderer = std::make_unique<MarkerRenderer>(*setup.layout, *setup.camera, setup.render);
    const int frames_per_loop = std::max(1, static_cast<int>(std::lround(o.loop_period_s * o.rate_hz)));
    loop = trajectoryPoses(o.region, frames_per_loop * o.odometryPerFrame());
  }

  bool blind(double t_s) const {
    return options.blind_period_s > 0.0 && std::fmod(t_s, options.blind_period_s) >= options.blind_period_s - options.blind_s;
  }

  cv::Mat image(const cairn::Pose2& truth, double t_s) const {
    const uint64_t seed = static_cast<uint64_t>(options.seed) * 1'000'003ULL + static_cast<uint64_t>(frame);
    if (!blind(t_s)) return renderer->render(truth, options.effects, seed);
    cv::Mat dark(setup.camera->size(), CV_8U, cv::Scalar(25));
    applyEffects(options.effects, seed, {}, &dark);
    return dark;
  }

  void step(cairn::bus::Runtime& rt) {
    const cairn::Pose2& truth = loop[static_cast<size_t>(tick % static_cast<int64_t>(loop.size()))];
    const double t_s = static_cast<double>(tick) / options.odometry_rate_hz;
    const cairn::Utime now = rt.now();  // one stamp for the odometry, the truth and the image
    const cairn::Pose2 T_odom_base = odometry.step(truth);
    const cairn::Pose2 delta = last_odometry.between(T_odom_base);
    last_odometry = T_odom_base;
    cairn::wheel_odometry_t odom{};
    odom.utime = now;
    odom.frame_id = "odom";
    odom.child_frame_id = "base_link";
    odom.x_m = T_odom_base.x();
    odom.y_m = T_odom_base.y();
    odom.yaw_rad = T_odom_base.yaw();
    odom.vx_mps = tick == 0 ? 0.0 : delta.x() * options.odometry_rate_hz;
    odom.vy_mps = tick == 0 ? 0.0 : delta.y() * options.odometry_rate_hz;
    odom.yaw_rate_radps = tick == 0 ? 0.0 : delta.yaw() * options.odometry_rate_hz;
    rt.bus().publish(options.odometry_out, odom);
    LocalizationResult exact;
    exact.T_field_base = truth;
    exact.covariance.setZero();
    rt.bus().publish(options.truth_out, toPoseMsg(now, exact, "map", "base_link"));
    // After the odometry of its stamp, so a localizer reading the log finds that odometry first.
    if (tick % options.odometryPerFrame() == 0) {
      rt.bus().publish(options.image_out, toImageMsg(now, image(truth, t_s), options.encoding, options.frame_id));
      ++frame;
    }
    ++tick;
    rt.setState("frame " + std::to_string(frame) + (blind(t_s) ? " (blind)" : ""));
  }
};

}  // namespace

// What --help says.
const cairn::bus::ProcessInfo kInfo{
    "camera-sim", "a simulated robot camera driving a closed loop on the marker field",
    {},
    {"CAMERA_IMAGE", "ODOM_WHEEL", "GROUND_TRUTH"},
    cairn::bus::kGenerates};

int main(int argc, char** argv) {
  return cairn::bus::runProcess(argc, argv, kInfo, [](cairn::bus::Runtime& rt) {
    auto sim = std::make_shared<CameraSim>(rt.loadOptions<CameraSimOptions>(), rt.flags().config_path);
    rt.every(1.0 / sim->options.odometry_rate_hz, [&rt, sim] { sim->step(rt); });
  });
}
