#include "fusion/enu.h"

#include <cmath>

#include "core/angles.h"

namespace cairn::fusion {
namespace {

constexpr double kSemiMajor = 6378137.0;
constexpr double kFlattening = 1.0 / 298.257223563;
constexpr double kEccentricity2 = kFlattening * (2.0 - kFlattening);

}  // namespace

Eigen::Vector3d geodeticToEcef(const Geodetic& point) {
  const double lat = degToRad(point.latitude_deg), lon = degToRad(point.longitude_deg);
  const double n = kSemiMajor / std::sqrt(1.0 - kEccentricity2 * std::sin(lat) * std::sin(lat));
  return {(n + point.altitude_m) * std::cos(lat) * std::cos(lon), (n + point.altitude_m) * std::cos(lat) * std::sin(lon),
          (n * (1.0 - kEccentricity2) + point.altitude_m) * std::sin(lat)};
}

EnuFrame::EnuFrame(const Geodetic& datum) : datum_(datum), origin_ecef_(geodeticToEcef(datum)) {
  const double lat = degToRad(datum.latitude_deg), lon = degToRad(datum.longitude_deg);
  R_enu_ecef_ << -std::sin(lon), std::cos(lon), 0.0,                                        //
      -std::sin(lat) * std::cos(lon), -std::sin(lat) * std::sin(lon), std::cos(lat),       //
      std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat);
}

Eigen::Vector3d EnuFrame::toEnu(const Geodetic& point) const {
  return R_enu_ecef_ * (geodeticToEcef(point) - origin_ecef_);
}

}  // namespace cairn::fusion
