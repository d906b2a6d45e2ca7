#pragma once

// WGS-84 geodetic coordinates to a local east-north-up frame at a datum.

#include <Eigen/Core>

namespace cairn::fusion {

struct Geodetic {
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
  double altitude_m = 0.0;
};

Eigen::Vector3d geodeticToEcef(const Geodetic& point);

class EnuFrame {
 public:
  explicit EnuFrame(const Geodetic& datum);
  Eigen::Vector3d toEnu(const Geodetic& point) const;
  const Geodetic& datum() const { return datum_; }

 private:
  Geodetic datum_;
  Eigen::Vector3d origin_ecef_;
  Eigen::Matrix3d R_enu_ecef_;
};

}  // namespace cairn::fusion
