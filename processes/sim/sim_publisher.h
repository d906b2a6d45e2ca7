#pragma once

#include "bus/bus.h"
#include "sim/sensor_data.h"
#include "sim/sonar_model.h"

namespace cairn::sim {

// Publishes simulated data on the standard channels; GROUND_TRUTH is for evaluation
// and the dashboard only, never for the stack.
class SimPublisher : public SensorSink {
 public:
  explicit SimPublisher(bus::Bus& bus) : bus_(bus) {}
  void onScan(const LaserScan& scan) override;
  void onTicks(const WheelTicks& ticks) override;
  void onOdometry(const WheelOdometrySample& odometry) override;
  void onImu(const ImuSample& imu) override;
  void onGps(const GpsFix& fix) override;
  void onGroundTruth(const GroundTruth& truth) override;
  void onSonar(const SonarReading& sonar) override;

 private:
  bus::Bus& bus_;
};

}  // namespace cairn::sim
