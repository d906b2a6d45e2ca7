#include "drivers/nmea.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace cairn::drivers::nmea {
namespace {

constexpr double kKnotToMps = 1852.0 / 3600.0;
constexpr double kKmhToMps = 1.0 / 3.6;
constexpr size_t kMaxSentence = 120;  // 82 in the standard; some receivers exceed it

uint8_t checksumOf(const std::string& body) {
  uint8_t sum = 0;
  for (char c : body) sum ^= static_cast<uint8_t>(c);
  return sum;
}

std::vector<std::string> split(const std::string& body) {
  std::vector<std::string> fields;
  std::string field;
  for (char c : body) {
    if (c == ',') {
      fields.push_back(field);
      field.clear();
    } else {
      field += c;
    }
  }
  fields.push_back(field);
  return fields;
}

bool toDouble(const std::string& s, double* value) {
  if (s.empty()) return false;
  char* end = nullptr;
  *value = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(*value);
}

double orZero(const std::string& s) {
  double v = 0.0;
  return toDouble(s, &v) ? v : 0.0;
}

// "hhmmss.ss" to seconds since midnight.
bool parseTime(const std::string& s, double* seconds) {
  double v = 0.0;
  if (s.size() < 6 || !toDouble(s, &v)) return false;
  const int hhmmss = static_cast<int>(v);
  *seconds = (hhmmss / 10000) * 3600.0 + ((hhmmss / 100) % 100) * 60.0 + (hhmmss % 100) + (v - hhmmss);
  return true;
}

// "ddmm.mmmm" / "dddmm.mmmm" with hemisphere to signed degrees.
bool parseCoordinate(const std::string& value, const std::string& hemisphere, double* deg) {
  double v = 0.0;
  if (!toDouble(value, &v) || hemisphere.size() != 1) return false;
  const double degrees = std::floor(v / 100.0);
  const double minutes = v - 100.0 * degrees;
  if (minutes >= 60.0) return false;
  *deg = degrees + minutes / 60.0;
  const char h = hemisphere[0];
  if (h == 'S' || h == 'W') *deg = -*deg;
  else if (h != 'N' && h != 'E') return false;
  return true;
}

std::string formatTime(double utc_s) {
  const int whole = static_cast<int>(utc_s);
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%02d%02d%05.2f", whole / 3600, (whole / 60) % 60,
                std::fmod(utc_s, 60.0));
  return buffer;
}

std::string formatCoordinate(double deg, bool latitude) {
  const double a = std::abs(deg);
  int degrees = static_cast<int>(a);
  double minutes = (a - degrees) * 60.0;
  if (std::round(minutes * 1e5) >= 60.0 * 1e5) {  // rounding would print 60.00000
    ++degrees;
    minutes = 0.0;
  }
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, latitude ? "%02d%08.5f,%c" : "%03d%08.5f,%c", degrees, minutes,
                latitude ? (deg < 0 ? 'S' : 'N') : (deg < 0 ? 'W' : 'E'));
  return buffer;
}

std::string fixed(double v, int decimals) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  return buffer;
}

}  // namespace

std::string frame(const std::string& body) {
  char tail[8];
  std::snprintf(tail, sizeof tail, "*%02X\r\n", checksumOf(body));
  return "$" + body + tail;
}

std::string encodeGga(const std::string& talker, const Gga& g) {
  std::ostringstream body;
  body << talker << "GGA," << formatTime(g.utc_s) << ',' << formatCoordinate(g.latitude_deg, true) << ','
       << formatCoordinate(g.longitude_deg, false) << ',' << g.quality << ',' << g.satellites << ','
       << fixed(g.hdop, 2) << ',' << fixed(g.altitude_m, 3) << ",M," << fixed(g.geoid_separation_m, 3) << ",M,,";
  return frame(body.str());
}

std::string encodeRmc(const std::string& talker, const Rmc& r) {
  std::ostringstream body;
  body << talker << "RMC," << formatTime(r.utc_s) << ',' << (r.valid ? 'A' : 'V') << ','
       << formatCoordinate(r.latitude_deg, true) << ',' << formatCoordinate(r.longitude_deg, false) << ','
       << fixed(r.speed_mps / kKnotToMps, 3) << ',' << fixed(r.course_deg, 2) << ",010126,,,"
       << (r.valid ? 'A' : 'N');
  return frame(body.str());
}

std::string encodeVtg(const std::string& talker, const Vtg& v) {
  std::ostringstream body;
  body << talker << "VTG," << fixed(v.course_true_deg, 2) << ",T,,M," << fixed(v.speed_mps / kKnotToMps, 3) << ",N,"
       << fixed(v.speed_mps / kKmhToMps, 3) << ",K,A";
  return frame(body.str());
}

std::optional<Sentence> parseBody(const std::string& body) {
  const auto f = split(body);
  if (f[0].size() != 5) return std::nullopt;
  const std::string type = f[0].substr(2);
  if (type == "GGA" && f.size() >= 10) {
    Gga g;
    if (!parseTime(f[1], &g.utc_s)) return std::nullopt;
    g.quality = std::atoi(f[6].c_str());
    g.satellites = std::atoi(f[7].c_str());
    g.hdop = orZero(f[8]);
    if (g.quality > 0) {
      if (!parseCoordinate(f[2], f[3], &g.latitude_deg) || !parseCoordinate(f[4], f[5], &g.longitude_deg) ||
          !toDouble(f[9], &g.altitude_m)) {
        return std::nullopt;
      }
    }
    if (f.size() >= 12) g.geoid_separation_m = orZero(f[11]);
    return g;
  }
  if (type == "RMC" && f.size() >= 9) {
    Rmc r;
    if (!parseTime(f[1], &r.utc_s) || f[2].size() != 1) return std::nullopt;
    r.valid = f[2] == "A";
    if (r.valid && (!parseCoordinate(f[3], f[4], &r.latitude_deg) || !parseCoordinate(f[5], f[6], &r.longitude_deg))) {
      return std::nullopt;
    }
    r.speed_mps = orZero(f[7]) * kKnotToMps;
    r.course_deg = orZero(f[8]);
    return r;
  }
  if (type == "VTG" && f.size() >= 8) {
    Vtg v;
    v.course_true_deg = orZero(f[1]);
    v.speed_mps = orZero(f[7]) * kKmhToMps;
    if (f[7].empty()) v.speed_mps = orZero(f[5]) * kKnotToMps;
    return v;
  }
  return std::nullopt;
}

void SentenceDecoder::finishLine(std::vector<Parsed>* out) {
  in_sentence_ = false;
  const size_t star = line_.rfind('*');
  if (star == std::string::npos || star + 3 != line_.size()) {
    ++stats_.checksum_errors;
    return;
  }
  const std::string body = line_.substr(0, star);
  char* end = nullptr;
  const long given = std::strtol(line_.c_str() + star + 1, &end, 16);
  if (end != line_.c_str() + line_.size() || given != checksumOf(body)) {
    ++stats_.checksum_errors;
    return;
  }
  if (auto sentence = parseBody(body)) {
    out->push_back(Parsed{*sentence, line_utime_});
    ++stats_.frames;
  } else if (body.size() >= 5 && (body.compare(2, 3, "GGA") == 0 || body.compare(2, 3, "RMC") == 0 ||
                                  body.compare(2, 3, "VTG") == 0)) {
    ++malformed_;
  } else {
    ++ignored_;
  }
}

void SentenceDecoder::feed(const uint8_t* data, size_t size, Utime utime, std::vector<Parsed>* out) {
  for (size_t i = 0; i < size; ++i) {
    const char c = static_cast<char>(data[i]);
    if (c == '$') {
      if (in_sentence_) ++stats_.checksum_errors;  // a sentence cut short by the next one
      in_sentence_ = true;
      line_.clear();
      line_utime_ = utime;
      garbage_.good();
      continue;
    }
    if (!in_sentence_) {
      if (c != '\r' && c != '\n') garbage_.skip(stats_);
      continue;
    }
    if (c == '\r' || c == '\n') {
      finishLine(out);
      continue;
    }
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7E || line_.size() > kMaxSentence) {
      ++stats_.checksum_errors;
      in_sentence_ = false;
      garbage_.absorb();
      continue;
    }
    line_ += c;
  }
}

int fixStatusOf(int gga_quality) {
  switch (gga_quality) {
    case 0: return -1;
    case 1: return 0;
    case 2: return 1;
    case 4:
    case 5: return 2;
    default: return 0;  // 6 (dead reckoning), 3 (PPS), 7, 8: a fix of unknown kind
  }
}

}  // namespace cairn::drivers::nmea
