#include "markers/aruco_dictionary.h"

#include <map>
#include <stdexcept>

namespace cairn::markers {

cv::Ptr<cv::aruco::Dictionary> makeDictionary(const std::string& name) {
  static const std::map<std::string, cv::aruco::PREDEFINED_DICTIONARY_NAME> kNames = {
      {"DICT_4X4_50", cv::aruco::DICT_4X4_50},   {"DICT_4X4_100", cv::aruco::DICT_4X4_100},
      {"DICT_4X4_250", cv::aruco::DICT_4X4_250}, {"DICT_5X5_100", cv::aruco::DICT_5X5_100},
      {"DICT_6X6_100", cv::aruco::DICT_6X6_100}, {"DICT_ARUCO_ORIGINAL", cv::aruco::DICT_ARUCO_ORIGINAL}};
  const auto it = kNames.find(name);
  if (it == kNames.end()) throw std::invalid_argument("unknown ArUco dictionary '" + name + "'");
  return cv::aruco::getPredefinedDictionary(it->second);
}

}  // namespace cairn::markers
