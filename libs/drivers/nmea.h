#pragma once

// NMEA 0183 sentences from a GNSS receiver: "$TTSSS,f1,f2,...*HH\r\n" with HH the XOR
// of the characters between '$' and '*'. Decoded: GGA (position, fix quality, HDOP,
// altitude), RMC (validity, speed, course), VTG (course, speed). Any talker (GP, GN,
// GL, GA ...). A fix is published per GGA, stamped at the reception of its '$'.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/time.h"
#include "drivers/decode_stats.h"

namespace cairn::drivers::nmea {

struct Gga {
  double utc_s = 0.0;  // seconds since midnight
  double latitude_deg = 0.0, longitude_deg = 0.0;
  int quality = 0;     // 0 none, 1 GPS, 2 DGPS/SBAS, 4 RTK fixed, 5 RTK float, 6 dead reckoning
  int satellites = 0;
  double hdop = 0.0;
  double altitude_m = 0.0;  // above mean sea level
  double geoid_separation_m = 0.0;
};

struct Rmc {
  double utc_s = 0.0;
  bool valid = false;  // status 'A'
  double latitude_deg = 0.0, longitude_deg = 0.0;
  double speed_mps = 0.0;
  double course_deg = 0.0;
};

struct Vtg {
  double course_true_deg = 0.0;
  double speed_mps = 0.0;
};

using Sentence = std::variant<Gga, Rmc, Vtg>;

struct Parsed {
  Sentence sentence;
  Utime utime = 0;
};

// Builds a complete sentence (with '$', checksum and CRLF) from its body ("GPGGA,...").
std::string frame(const std::string& body);
std::string encodeGga(const std::string& talker, const Gga& gga);
std::string encodeRmc(const std::string& talker, const Rmc& rmc);
std::string encodeVtg(const std::string& talker, const Vtg& vtg);

// Parses one sentence body (between '$' and '*', checksum already checked); nullopt for
// types we do not decode or malformed fields.
std::optional<Sentence> parseBody(const std::string& body);

class SentenceDecoder {
 public:
  void feed(const uint8_t* data, size_t size, Utime utime, std::vector<Parsed>* out);
  const DecodeStats& stats() const { return stats_; }
  int64_t ignoredSentences() const { return ignored_; }  // good checksum, type not decoded
  int64_t malformed() const { return malformed_; }      // good checksum, bad fields

 private:
  void finishLine(std::vector<Parsed>* out);
  std::string line_;
  Utime line_utime_ = 0;
  bool in_sentence_ = false;
  DecodeStats stats_;
  GarbageCounter garbage_;
  int64_t ignored_ = 0, malformed_ = 0;
};

// GGA quality to gps_fix_t status: -1 no fix, 0 fix, 1 SBAS/DGPS, 2 RTK (GBAS).
int fixStatusOf(int gga_quality);

}  // namespace cairn::drivers::nmea
