#include "rplidar_session.h"

#include <spdlog/spdlog.h>

namespace cairn::drivers {

using rplidar::ResponseDecoder;

RplidarSession::RplidarSession(SerialDriver& driver, RplidarSessionOptions options, RevolutionOptions revolution,
                               double latency_correction_s)
    : driver_(driver), options_(options), assembler_(revolution, latency_correction_s) {}

void RplidarSession::enter(Step step, Utime now, double wait_s) {
  step_ = step;
  deadline_ = now + secondsToUtime(wait_s);
}

void RplidarSession::connected(Utime now) {
  decoder_ = ResponseDecoder();
  assembler_.reset();
  failures_ = 0;
  send(rplidar::encodeRequest(rplidar::kCmdStop));
  enter(Step::kStopping, now, 0.02);  // the protocol asks for >= 1 ms before the next request
}

void RplidarSession::fail(Utime now, const char* what) {
  spdlog::warn("lidar: {} (attempt {})", what, failures_ + 1);
  if (++failures_ >= 3) {
    driver_.link().drop(now, what);
    return;
  }
  send(rplidar::encodeRequest(rplidar::kCmdStop));
  decoder_.expect(ResponseDecoder::Expect::kNothing);
  enter(Step::kStopping, now, 0.02);
}

void RplidarSession::tick(Utime now) {
  switch (step_) {
    case Step::kStopping:
    case Step::kResetting:
      if (now < deadline_) return;
      driver_.link().port().flushInput();
      send(rplidar::encodeRequest(rplidar::kCmdGetHealth));
      decoder_.expect(ResponseDecoder::Expect::kHealth);
      enter(Step::kHealth, now, options_.response_timeout_s);
      return;
    case Step::kHealth:
    case Step::kInfo:
      if (now > deadline_) fail(now, step_ == Step::kHealth ? "no answer to GET_HEALTH" : "no answer to GET_INFO");
      return;
    case Step::kSpinup:
      if (now < deadline_) return;
      if (options_.scan_mode == "express") {
        send(rplidar::encodeExpressScanRequest());
        decoder_.expect(ResponseDecoder::Expect::kExpressScan);
      } else {
        send(rplidar::encodeRequest(rplidar::kCmdScan));
        decoder_.expect(ResponseDecoder::Expect::kScan);
      }
      assembler_.reset();
      last_sample_ = now;
      step_ = Step::kScanning;
      return;
    case Step::kScanning:
      if (now - last_sample_ > secondsToUtime(options_.scan_timeout_s)) fail(now, "scan went quiet");
      return;
  }
}

void RplidarSession::bytes(const std::vector<uint8_t>& data, Utime received) {
  ResponseDecoder::Output out;
  decoder_.feed(data.data(), data.size(), received, &out);
  if (out.health && step_ == Step::kHealth) {
    if (out.health->status >= 2) {
      spdlog::warn("lidar: health error code {:#06x}; resetting", out.health->error_code);
      send(rplidar::encodeRequest(rplidar::kCmdReset));
      enter(Step::kResetting, received, 1.0);  // the device reboots and prints a banner
      return;
    }
    send(rplidar::encodeRequest(rplidar::kCmdGetInfo));
    decoder_.expect(ResponseDecoder::Expect::kInfo);
    enter(Step::kInfo, received, options_.response_timeout_s);
  }
  if (out.info && step_ == Step::kInfo) {
    if (!info_ || !(*info_ == *out.info)) {
      std::string serial;
      for (uint8_t b : out.info->serial) serial += fmt::format("{:02X}", b);
      spdlog::info("lidar: model {:#04x}, firmware {}.{:02d}, hardware {}, serial {}", out.info->model,
                   out.info->firmware_major, out.info->firmware_minor, out.info->hardware, serial);
    }
    info_ = out.info;
    send(rplidar::encodeMotorPwmRequest(static_cast<uint16_t>(options_.motor_pwm)));
    driver_.link().port().setDtr(false);  // A1: DTR low starts the motor
    enter(Step::kSpinup, received, options_.motor_spinup_s);
  }
  for (const auto& sample : out.samples) {
    last_sample_ = received;
    failures_ = 0;
    if (auto scan = assembler_.add(sample)) {
      ++scans_;
      if (on_scan) on_scan(*scan);
    }
  }
}

void RplidarSession::stop() {
  send(rplidar::encodeRequest(rplidar::kCmdStop));
  send(rplidar::encodeMotorPwmRequest(0));
  driver_.link().port().setDtr(true);
}

std::string RplidarSession::describe() const {
  switch (step_) {
    case Step::kScanning: {
      const double period = assembler_.periodS();
      return options_.scan_mode + " scan" + (period > 0 ? fmt::format(", {:.1f} Hz", 1.0 / period) : std::string());
    }
    case Step::kHealth: return "asking health";
    case Step::kInfo: return "asking device info";
    case Step::kSpinup: return "motor spin-up";
    default: return "starting";
  }
}

}  // namespace cairn::drivers
