#include "markers/field_layout.h"

#include <cmath>
#include <set>

namespace cairn::markers {

bool FieldLayoutOptions::isValid(std::string* error) const {
  if (markers.empty()) {
    *error = "the field has no markers";
    return false;
  }
  std::set<int> ids;
  for (const auto& marker : markers) {
    if (!ids.insert(marker.id).second) {
      *error = "marker id " + std::to_string(marker.id) + " appears twice";
      return false;
    }
  }
  return true;
}

FieldLayout::FieldLayout(FieldLayoutOptions options) : options_(std::move(options)) {
  std::string error;
  if (!options_.isValid(&error)) throw options::Error("field layout: " + error);
}

const MarkerSpec* FieldLayout::find(int id) const {
  const int i = indexOf(id);
  return i < 0 ? nullptr : &options_.markers[static_cast<size_t>(i)];
}

int FieldLayout::indexOf(int id) const {
  for (size_t i = 0; i < options_.markers.size(); ++i) {
    if (options_.markers[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

Eigen::Isometry3d FieldLayout::T_field_marker(const MarkerSpec& marker) const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(marker.x_m, marker.y_m, marker.z_m);
  const double c = std::cos(marker.yaw_rad), s = std::sin(marker.yaw_rad);
  if (marker.kind == "floor") {
    T.linear() = Eigen::AngleAxisd(marker.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  } else {
    // Upright: z along the horizontal normal, y up, x = y cross z.
    const Eigen::Vector3d z(c, s, 0.0), y(0.0, 0.0, 1.0);
    T.linear().col(0) = y.cross(z);
    T.linear().col(1) = y;
    T.linear().col(2) = z;
  }
  return T;
}

std::array<Eigen::Vector3d, 4> markerCorners(double side_m) {
  const double h = side_m / 2.0;
  return {Eigen::Vector3d(-h, h, 0), Eigen::Vector3d(h, h, 0), Eigen::Vector3d(h, -h, 0), Eigen::Vector3d(-h, -h, 0)};
}

std::array<Eigen::Vector3d, 4> FieldLayout::cornersInField(const MarkerSpec& marker, double half_side_m) const {
  const double side = half_side_m > 0.0 ? 2.0 * half_side_m : marker.size_m;
  const Eigen::Isometry3d T = T_field_marker(marker);
  auto corners = markerCorners(side);
  for (auto& corner : corners) corner = T * corner;
  return corners;
}

}  // namespace cairn::markers
