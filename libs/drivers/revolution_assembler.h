#pragma once

// Turns the RPLIDAR sample stream into one LaserScan per revolution: the scan is
// published when the first sample of the next revolution arrives. Stamps come from the
// host clock: utime is the reception time of the first sample minus the configured
// latency; beam i's time offset is its angle travelled since the first beam over 360°
// times the measured revolution period (time between consecutive revolution starts),
// which is smoother than the reception times of batched reads.

#include <optional>
#include <string>

#include "core/laser_scan.h"
#include "core/options.h"
#include "drivers/rplidar_protocol.h"

namespace cairn::drivers {

struct RevolutionOptions {
  // The RPLIDAR reports clockwise angles; a sensor mounted upside down turns counter-
  // clockwise seen from above, like REP-103 angles.
  bool upside_down = false;
  double angle_offset_deg = 0.0;  // added to the device angle before the conversion
  double range_min_m = 0.15;
  double range_max_m = 12.0;
  int min_beams = 100;            // revolutions with fewer samples are dropped (counted)
  // Range calibration (cairn-calibrate's range_scale and range_bias): the device reads
  // range_scale * true range + range_bias_m, so the scan carries (reading - bias) / scale.
  double range_scale = 1.0;
  double range_bias_m = 0.0;
  template <class V> void visit(V& v) {
    v("upside_down", upside_down);
    v("angle_offset_deg", angle_offset_deg, options::Range(-360.0, 360.0));
    v("range_min_m", range_min_m, options::Range(0.0, 100.0));
    v("range_max_m", range_max_m, options::Range(0.01, 100.0));
    v("min_beams", min_beams, options::Range(1, 100000));
    v("range_scale", range_scale, options::Range(0.5, 2.0));
    v("range_bias_m", range_bias_m, options::Range(-1.0, 1.0));
  }
};

class RevolutionAssembler {
 public:
  RevolutionAssembler(RevolutionOptions options, double latency_correction_s)
      : options_(options), latency_us_(secondsToUtime(latency_correction_s)) {}

  // Adds one sample; returns the finished revolution when this sample starts a new one.
  std::optional<LaserScan> add(const rplidar::Sample& sample);
  // After a reconnect or a scan restart: forget the partial revolution and the period.
  void reset();

  // REP-103 angle (radians, counter-clockwise, in [-pi, pi)) of a device angle.
  double toRadians(double device_angle_deg) const;
  int64_t shortRevolutions() const { return short_revolutions_; }
  double periodS() const { return period_s_; }

 private:
  RevolutionOptions options_;
  Utime latency_us_;
  LaserScan current_;
  std::vector<double> device_angles_;
  Utime start_utime_ = 0;
  bool have_start_ = false;
  double period_s_ = 0.0;
  int64_t short_revolutions_ = 0;
};

}  // namespace cairn::drivers
