// cairn-gps-driver: a GNSS receiver speaking NMEA 0183 -> GPS (gps_fix_t), one fix per
// GGA with its fix quality; RMC marks fixes void, RMC/VTG give the ground speed shown
// in the status line. Stamped at the reception of the GGA's '$' minus the latency.

#include <algorithm>
#include <memory>

#include <spdlog/fmt/fmt.h>

#include "bus/runtime.h"
#include "cairn/gps_fix_t.hpp"
#include "drivers/nmea.h"
#include "serial_driver.h"

namespace {

struct GpsDriverOptions {
  cairn::drivers::SerialDriverOptions driver;
  std::string channel = "GPS";
  std::string frame_id = "gps";
  double uere_m = 3.0;  // user equivalent range error: sigma = HDOP * UERE
  template <class V> void visit(V& v) {
    v("driver", driver);
    v("channel", channel);
    v("frame_id", frame_id);
    v("uere_m", uere_m, cairn::options::Range(0.001, 100.0));
  }
};

struct GpsState {
  cairn::drivers::nmea::SentenceDecoder decoder;
  bool rmc_void = false;
  double speed_mps = 0.0;
  int satellites = 0, quality = 0;
};

cairn::gps_fix_t toMsg(const cairn::drivers::nmea::Gga& gga, const GpsState& state, const GpsDriverOptions& o,
                       cairn::Utime utime) {
  cairn::gps_fix_t msg;
  msg.utime = utime;
  msg.frame_id = o.frame_id;
  msg.status = static_cast<int8_t>(state.rmc_void ? -1 : cairn::drivers::nmea::fixStatusOf(gga.quality));
  msg.latitude_deg = gga.latitude_deg;
  msg.longitude_deg = gga.longitude_deg;
  msg.altitude_m = gga.altitude_m + gga.geoid_separation_m;  // MSL + separation = above the ellipsoid
  std::fill(std::begin(msg.position_covariance_m2), std::end(msg.position_covariance_m2), 0.0);
  const double sigma = std::max(gga.hdop, 0.5) * o.uere_m;
  msg.position_covariance_m2[0] = msg.position_covariance_m2[4] = sigma * sigma;
  msg.position_covariance_m2[8] = 4.0 * sigma * sigma;  // vertical is about twice as poor
  msg.covariance_type = 1;  // approximated from HDOP
  return msg;
}

}  // namespace

// What --help says.
const cairn::bus::ProcessInfo kInfo{
    "gps-driver", "a GNSS receiver speaking NMEA 0183 on a serial port, one fix per GGA",
    {},
    {"GPS"},
    cairn::bus::kLiveOnly};

int main(int argc, char** argv) {
  using namespace cairn;
  namespace nmea = drivers::nmea;
  return bus::runProcess(argc, argv, kInfo, [](bus::Runtime& rt) {
    const auto options = rt.loadOptions<GpsDriverOptions>();
    auto driver = std::make_shared<drivers::SerialDriver>(rt, options.driver, options.channel);
    auto state = std::make_shared<GpsState>();
    driver->on_connected = [state](Utime) { *state = GpsState(); };
    driver->on_bytes = [&rt, options, driver, state](const std::vector<uint8_t>& bytes, Utime received) {
      std::vector<nmea::Parsed> sentences;
      state->decoder.feed(bytes.data(), bytes.size(), received, &sentences);
      for (const auto& parsed : sentences) {
        if (const auto* rmc = std::get_if<nmea::Rmc>(&parsed.sentence)) {
          state->rmc_void = !rmc->valid;
          state->speed_mps = rmc->speed_mps;
        } else if (const auto* vtg = std::get_if<nmea::Vtg>(&parsed.sentence)) {
          state->speed_mps = vtg->speed_mps;
        } else if (const auto* gga = std::get_if<nmea::Gga>(&parsed.sentence)) {
          state->quality = gga->quality;
          state->satellites = gga->satellites;
          rt.bus().publish(options.channel, toMsg(*gga, *state, options, driver->stamp(parsed.utime)));
        }
      }
      driver->reportBadFrames(state->decoder.stats().badFrames() + state->decoder.malformed());
    };
    driver->describe = [state] {
      return fmt::format("quality {}, {} satellites, {:.2f} m/s", state->quality, state->satellites, state->speed_mps);
    };
    driver->start();
  });
}
