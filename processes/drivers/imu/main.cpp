// cairn-imu-driver: a WitMotion IMU (WT901/JY901 standard protocol, see
// libs/drivers/witmotion.h) on a serial port -> IMU, one message per output group,
// stamped at the reception of the group's first frame minus the latency correction.

#include <algorithm>
#include <memory>

#include "bus/runtime.h"
#include "cairn/imu_t.hpp"
#include "drivers/witmotion.h"
#include "serial_driver.h"

namespace {

struct ImuDriverOptions {
  cairn::drivers::SerialDriverOptions driver;
  std::string channel = "IMU";
  std::string frame_id = "imu";
  double gyro_noise_radps = 0.002;   // variances on the diagonals (data sheet or calibration)
  double accel_noise_mps2 = 0.02;
  double orientation_noise_rad = 0.01;
  template <class V> void visit(V& v) {
    v("driver", driver);
    v("channel", channel);
    v("frame_id", frame_id);
    v("gyro_noise_radps", gyro_noise_radps, cairn::options::Range(0.0, 10.0));
    v("accel_noise_mps2", accel_noise_mps2, cairn::options::Range(0.0, 100.0));
    v("orientation_noise_rad", orientation_noise_rad, cairn::options::Range(0.0, 10.0));
  }
};

void diagonal(double* m, double value) {
  std::fill(m, m + 9, 0.0);
  m[0] = m[4] = m[8] = value;
}

cairn::imu_t toMsg(const cairn::drivers::witmotion::ImuSample& s, const ImuDriverOptions& o, cairn::Utime utime) {
  cairn::imu_t msg;
  msg.utime = utime;
  msg.frame_id = o.frame_id;
  msg.has_orientation = s.has_orientation;
  std::copy(s.orientation_wxyz, s.orientation_wxyz + 4, msg.orientation_wxyz);
  std::copy(s.angular_velocity_radps, s.angular_velocity_radps + 3, msg.angular_velocity_radps);
  std::copy(s.linear_acceleration_mps2, s.linear_acceleration_mps2 + 3, msg.linear_acceleration_mps2);
  diagonal(msg.orientation_covariance, s.has_orientation ? o.orientation_noise_rad * o.orientation_noise_rad : -1.0);
  diagonal(msg.angular_velocity_covariance, o.gyro_noise_radps * o.gyro_noise_radps);
  diagonal(msg.linear_acceleration_covariance, o.accel_noise_mps2 * o.accel_noise_mps2);
  return msg;
}

struct ImuState {
  cairn::drivers::witmotion::FrameDecoder decoder;
  cairn::drivers::witmotion::ImuAssembler assembler;
};

}  // namespace

// What --help says.
const cairn::bus::ProcessInfo kInfo{
    "imu-driver", "a WitMotion IMU (WT901/JY901 protocol) on a serial port",
    {},
    {"IMU"},
    cairn::bus::kLiveOnly};

int main(int argc, char** argv) {
  using namespace cairn;
  return bus::runProcess(argc, argv, kInfo, [](bus::Runtime& rt) {
    const auto options = rt.loadOptions<ImuDriverOptions>();
    auto driver = std::make_shared<drivers::SerialDriver>(rt, options.driver, options.channel);
    auto state = std::make_shared<ImuState>();
    driver->on_connected = [state](Utime) { *state = ImuState(); };
    driver->on_bytes = [&rt, options, driver, state](const std::vector<uint8_t>& bytes, Utime received) {
      std::vector<drivers::witmotion::Frame> frames;
      state->decoder.feed(bytes.data(), bytes.size(), received, &frames);
      for (const auto& frame : frames) {
        if (auto sample = state->assembler.add(frame)) {
          rt.bus().publish(options.channel, toMsg(*sample, options, driver->stamp(sample->utime)));
        }
      }
      driver->reportBadFrames(state->decoder.stats().badFrames());
    };
    driver->start();
  });
}
