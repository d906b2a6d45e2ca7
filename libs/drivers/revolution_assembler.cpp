#include "drivers/revolution_assembler.h"

#include <cmath>
#include <limits>

#include "core/angles.h"

namespace cairn::drivers {

double RevolutionAssembler::toRadians(double device_angle_deg) const {
  const double deg = device_angle_deg + options_.angle_offset_deg;
  return wrapAngle(degToRad(options_.upside_down ? deg : -deg));
}

void RevolutionAssembler::reset() {
  current_ = LaserScan();
  device_angles_.clear();
  have_start_ = false;
  period_s_ = 0.0;
}

std::optional<LaserScan> RevolutionAssembler::add(const rplidar::Sample& sample) {
  std::optional<LaserScan> finished;
  if (sample.start) {
    if (have_start_) {
      const double period = utimeToSeconds(sample.utime - start_utime_);
      // Smooth the measured period; the first measurement seeds it.
      period_s_ = period_s_ > 0 ? 0.8 * period_s_ + 0.2 * period : period;
      if (static_cast<int>(current_.size()) >= options_.min_beams && period_s_ > 0) {
        current_.scan_period_s = static_cast<float>(period_s_);
        current_.time_offset_s.resize(current_.size());
        for (size_t i = 0; i < current_.size(); ++i) {
          double travelled = device_angles_[i] - device_angles_[0];
          if (travelled < 0) travelled += 360.0;
          current_.time_offset_s[i] = static_cast<float>(travelled / 360.0 * period_s_);
        }
        finished = std::move(current_);
      } else {
        ++short_revolutions_;
      }
    }
    current_ = LaserScan();
    device_angles_.clear();
    current_.utime = sample.utime - latency_us_;
    current_.range_min_m = static_cast<float>(options_.range_min_m);
    current_.range_max_m = static_cast<float>(options_.range_max_m);
    start_utime_ = sample.utime;
    have_start_ = true;
  }
  if (!have_start_) return finished;  // the partial revolution before the first start
  const double range_m = (sample.distance_mm / 1000.0 - options_.range_bias_m) / options_.range_scale;
  current_.ranges_m.push_back(sample.distance_mm > 0 ? static_cast<float>(range_m)
                                                     : std::numeric_limits<float>::infinity());
  current_.angles_rad.push_back(static_cast<float>(toRadians(sample.angle_deg)));
  current_.intensities.push_back(static_cast<float>(sample.quality));
  device_angles_.push_back(sample.angle_deg);
  return finished;
}

}  // namespace cairn::drivers
