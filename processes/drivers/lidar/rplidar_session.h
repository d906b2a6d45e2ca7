#pragma once

// The host side of an RPLIDAR conversation, from connect to streaming: STOP, GET_HEALTH
// (RESET on error), GET_INFO, motor on, SCAN or EXPRESS_SCAN; then samples become
// revolutions. A step that gets no answer, or a scan that goes quiet, starts over;
// three failures in a row drop the link (reconnect with back-off).

#include <functional>
#include <optional>

#include "drivers/revolution_assembler.h"
#include "drivers/rplidar_protocol.h"
#include "lidar_options.h"
#include "serial_driver.h"

namespace cairn::drivers {

class RplidarSession {
 public:
  RplidarSession(SerialDriver& driver, RplidarSessionOptions options, RevolutionOptions revolution,
                 double latency_correction_s);

  std::function<void(const LaserScan&)> on_scan;

  void connected(Utime now);
  void bytes(const std::vector<uint8_t>& data, Utime received);
  void tick(Utime now);
  void stop();  // at shutdown: scan off, motor off
  std::string describe() const;
  int64_t badFrames() const { return decoder_.stats().badFrames() + assembler_.shortRevolutions(); }

 private:
  enum class Step { kStopping, kHealth, kInfo, kSpinup, kScanning, kResetting };
  void enter(Step step, Utime now, double wait_s);
  void fail(Utime now, const char* what);
  void send(const std::vector<uint8_t>& bytes) { driver_.write(bytes); }

  SerialDriver& driver_;
  RplidarSessionOptions options_;
  rplidar::ResponseDecoder decoder_;
  RevolutionAssembler assembler_;
  Step step_ = Step::kStopping;
  Utime deadline_ = 0;
  Utime last_sample_ = 0;
  int failures_ = 0;
  std::optional<rplidar::DeviceInfo> info_;
  int64_t scans_ = 0;
};

}  // namespace cairn::drivers
