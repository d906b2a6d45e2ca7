#include "io/carmen_reader.h"

#include <utility>

#include "io/carmen_parse.h"
#include "io/tokens.h"

namespace cairn::io {
namespace {

template <class T> std::optional<CarmenRecord> unpack(carmen::Parsed<T>&& parsed, std::string* error) {
  if (auto* value = std::get_if<T>(&parsed)) return CarmenRecord(std::move(*value));
  *error = std::get<std::string>(parsed);
  return std::nullopt;
}

}  // namespace

CarmenReader::CarmenReader(const std::string& path, CarmenReadOptions options) : lines_(path), options_(options) {}

std::optional<CarmenRecord> CarmenReader::next() {
  std::string line;
  while (lines_.next(&line)) {
    if (auto record = parse(line)) return record;
  }
  if (!lines_.error().empty()) skips_.add("damaged gzip stream", lines_.error());
  return std::nullopt;
}

bool CarmenReader::isPoseEcho(const CarmenOdom& odom, const std::optional<Pose2>& previous_flaser) const {
  return options_.skip_pose_echo && previous_flaser && odom.T_odom_base.isApprox(*previous_flaser, 1e-9);
}

std::optional<CarmenRecord> CarmenReader::parse(const std::string& line) {
  const auto tokens = splitTokens(line);
  const auto previous_flaser = std::exchange(previous_flaser_pose_, std::nullopt);
  if (tokens.empty() || tokens[0][0] == '#') return std::nullopt;
  const std::string_view tag = tokens[0];
  const std::string where = atLine(lines_.path(), lines_.lineNumber());
  std::string error;
  std::optional<CarmenRecord> record;
  if (tag == "FLASER" || tag == "RLASER") {
    record = unpack(carmen::parseFlaser(tokens), &error);
    if (record && tag == "FLASER") previous_flaser_pose_ = std::get<CarmenLaser>(*record).T_odom_laser;
  } else if (tag == "ROBOTLASER1" || tag == "ROBOTLASER2") {
    record = unpack(carmen::parseRobotLaser(tokens), &error);
  } else if (tag.substr(0, 8) == "RAWLASER" && tag.size() == 9) {
    record = unpack(carmen::parseRawLaser(tokens), &error);
  } else if (tag == "ODOM") {
    record = unpack(carmen::parseOdom(tokens), &error);
    if (record && isPoseEcho(std::get<CarmenOdom>(*record), previous_flaser)) {
      skips_.add("ODOM echo of FLASER", where);
      return std::nullopt;
    }
  } else if (tag == "PARAM") {
    record = unpack(carmen::parseParam(tokens), &error);
  } else {
    skips_.add("record type " + std::string(tag) + " not read", where);
    return std::nullopt;
  }
  if (!record) skips_.add("bad " + std::string(tag) + " line", where, error);
  return record;
}

}  // namespace cairn::io
