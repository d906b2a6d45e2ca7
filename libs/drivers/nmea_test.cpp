#include "drivers/nmea.h"

#include "testing/catch.h"

namespace cairn::drivers::nmea {
namespace {

std::vector<Parsed> decodeAll(const std::string& text, SentenceDecoder* decoder) {
  std::vector<Parsed> out;
  decoder->feed(reinterpret_cast<const uint8_t*>(text.data()), text.size(), 7, &out);
  return out;
}

}  // namespace

TEST_CASE("GGA RMC and VTG sentences of a real receiver decode") {
  // A typical u-blox fix (GGA and RMC as printed in receiver manuals).
  const std::string text =
      "$GPGGA,092750.000,5321.6802,N,00630.3372,W,1,8,1.03,61.7,M,55.2,M,,*76\r\n"
      "$GPRMC,092750.000,A,5321.6802,N,00630.3372,W,0.02,31.66,280511,,,A*43\r\n"
      "$GPVTG,31.66,T,,M,0.02,N,0.04,K,A*09\r\n";
  SentenceDecoder decoder;
  const auto out = decodeAll(text, &decoder);
  REQUIRE(out.size() == 3);
  const auto& gga = std::get<Gga>(out[0].sentence);
  CHECK(gga.utc_s == Approx(9 * 3600 + 27 * 60 + 50));
  CHECK(gga.latitude_deg == Approx(53 + 21.6802 / 60));
  CHECK(gga.longitude_deg == Approx(-(6 + 30.3372 / 60)));
  CHECK(gga.quality == 1);
  CHECK(gga.satellites == 8);
  CHECK(gga.hdop == Approx(1.03));
  CHECK(gga.altitude_m == Approx(61.7));
  const auto& rmc = std::get<Rmc>(out[1].sentence);
  CHECK(rmc.valid);
  CHECK(rmc.speed_mps == Approx(0.02 * 1852 / 3600));
  CHECK(rmc.course_deg == Approx(31.66));
  CHECK(std::get<Vtg>(out[2].sentence).speed_mps == Approx(0.04 / 3.6));
  CHECK(out[0].utime == 7);
  CHECK(decoder.stats().badFrames() == 0);
}

TEST_CASE("encoded sentences round-trip and carry correct checksums") {
  Gga gga;
  gga.utc_s = 3600 * 23 + 59 * 60 + 59.5;
  gga.latitude_deg = -33.8567844;
  gga.longitude_deg = 151.2152967;
  gga.quality = 4;
  gga.satellites = 14;
  gga.hdop = 0.6;
  gga.altitude_m = 12.345;
  Rmc rmc;
  rmc.utc_s = gga.utc_s;
  rmc.valid = true;
  rmc.latitude_deg = gga.latitude_deg;
  rmc.longitude_deg = gga.longitude_deg;
  rmc.speed_mps = 1.5;
  rmc.course_deg = 270.25;
  const std::string text = encodeGga("GN", gga) + encodeRmc("GN", rmc) + encodeVtg("GN", {270.25, 1.5});
  SentenceDecoder decoder;
  const auto out = decodeAll(text, &decoder);
  REQUIRE(out.size() == 3);
  const auto& g = std::get<Gga>(out[0].sentence);
  CHECK(g.utc_s == Approx(gga.utc_s));
  CHECK(g.latitude_deg == Approx(gga.latitude_deg).margin(2e-7));
  CHECK(g.longitude_deg == Approx(gga.longitude_deg).margin(2e-7));
  CHECK(g.quality == 4);
  CHECK(g.altitude_m == Approx(12.345));
  CHECK(std::get<Rmc>(out[1].sentence).speed_mps == Approx(1.5).margin(1e-3));
  CHECK(std::get<Vtg>(out[2].sentence).course_true_deg == Approx(270.25));
  CHECK(fixStatusOf(g.quality) == 2);
  CHECK(fixStatusOf(0) == -1);
}

TEST_CASE("NMEA checksums reject flipped bits and garbage and cut sentences are counted") {
  const std::string good = "$GPGGA,092750.000,5321.6802,N,00630.3372,W,1,8,1.03,61.7,M,55.2,M,,*76\r\n";
  for (size_t i = 1; i + 2 < good.size(); ++i) {
    for (int bit = 0; bit < 7; ++bit) {
      std::string bad = good;
      bad[i] = static_cast<char>(bad[i] ^ (1 << bit));
      SentenceDecoder decoder;
      for (const auto& p : decodeAll(bad, &decoder)) {
        // A flip that still passes could only be one that XORs away: never for one bit.
        FAIL("decoded a corrupted sentence: " << bad << " as type " << p.sentence.index());
      }
    }
  }
  SentenceDecoder decoder;
  const auto out = decodeAll("x\x01\xff\xfe" "garbage$GPGGA,0927" + good + "$GPZDA,1,2,3*00\r\n" + good, &decoder);
  CHECK(out.size() == 2);
  CHECK(decoder.stats().garbage_runs == 1);
  CHECK(decoder.stats().checksum_errors == 2);  // the cut GGA and the ZDA with a wrong sum
}

}  // namespace cairn::drivers::nmea
