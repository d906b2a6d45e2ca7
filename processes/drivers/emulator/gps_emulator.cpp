#include "gps_emulator.h"

#include <cmath>

#include "cairn/gps_fix_t.hpp"
#include "core/angles.h"

namespace cairn::drivers {

void GpsEmulator::onGps(const sim::GpsFix& fix, Utime now) {
  if (!plugged()) return;
  double speed = 0.0, course = 0.0;
  if (last_ && fix.utime > last_->utime) {
    const double north = degToRad(fix.latitude_deg - last_->latitude_deg) * 6378137.0;
    const double east = degToRad(fix.longitude_deg - last_->longitude_deg) * 6378137.0 * std::cos(degToRad(fix.latitude_deg));
    speed = std::hypot(north, east) / utimeToSeconds(fix.utime - last_->utime);
    course = std::fmod(radToDeg(std::atan2(east, north)) + 360.0, 360.0);
  }
  last_ = fix;
  const double utc_s = std::fmod(utimeToSeconds(now), 86400.0);
  nmea::Gga gga;
  gga.utc_s = utc_s;
  gga.latitude_deg = fix.latitude_deg;
  gga.longitude_deg = fix.longitude_deg;
  gga.quality = options_.quality;
  gga.satellites = options_.satellites;
  gga.hdop = fix.sigma_m / options_.uere_m;
  gga.altitude_m = fix.altitude_m;
  nmea::Rmc rmc{utc_s, options_.quality > 0, fix.latitude_deg, fix.longitude_deg, speed, course};
  const std::string sentences = nmea::encodeRmc(options_.talker, rmc) + nmea::encodeVtg(options_.talker, {course, speed}) +
                                nmea::encodeGga(options_.talker, gga);
  // One send per sentence, so the fault injector works per frame as for the other devices.
  size_t start = 0;
  for (size_t end; (end = sentences.find('\n', start)) != std::string::npos; start = end + 1) {
    send(std::vector<uint8_t>(sentences.begin() + static_cast<long>(start), sentences.begin() + static_cast<long>(end) + 1));
  }
  // What the receiver says, as the driver will read it back.
  const std::string body = nmea::encodeGga(options_.talker, gga);
  const auto parsed = nmea::parseBody(body.substr(1, body.find('*') - 1));
  cairn::gps_fix_t msg{};
  msg.utime = now;
  msg.frame_id = "gps";
  if (parsed) {
    const auto& g = std::get<nmea::Gga>(*parsed);
    msg.status = static_cast<int8_t>(nmea::fixStatusOf(g.quality));
    msg.latitude_deg = g.latitude_deg;
    msg.longitude_deg = g.longitude_deg;
    msg.altitude_m = g.altitude_m;
  }
  bus_.publish("EMU_GPS", msg);
}

}  // namespace cairn::drivers
