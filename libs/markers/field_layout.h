#pragma once

// Where the field's ArUco markers are: id, size and pose in the field frame (x along
// the long side, y along the short side, z up, origin in a corner). A floor marker lies
// flat, its x axis at yaw_rad; a wall marker stands upright, its normal (marker z)
// pointing along yaw_rad into the field. Marker frames follow OpenCV's ArUco
// convention: x right, y up in the printed image, z out of the paper; size_m is the
// side of the black square.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/options.h"

namespace cairn::markers {

struct MarkerSpec {
  int id = 0;
  std::string kind = "floor";  // "floor" or "wall"
  double x_m = 0.0;
  double y_m = 0.0;
  double z_m = 0.0;
  double yaw_rad = 0.0;
  double size_m = 0.05;
  template <class V> void visit(V& v) {
    v("id", id, options::Range(0, 999));
    v("kind", kind, options::OneOf{"floor", "wall"});
    v("x_m", x_m, options::Range(-100.0, 100.0));
    v("y_m", y_m, options::Range(-100.0, 100.0));
    v("z_m", z_m, options::Range(-10.0, 10.0));
    v("yaw_rad", yaw_rad, options::Range(-7.0, 7.0));
    v("size_m", size_m, options::Range(0.005, 2.0));
  }
};

struct FieldLayoutOptions {
  double width_m = 1.7;
  double height_m = 1.2;
  std::string dictionary = "DICT_4X4_100";
  std::vector<MarkerSpec> markers;
  template <class V> void visit(V& v) {
    v("width_m", width_m, options::Range(0.01, 1000.0));
    v("height_m", height_m, options::Range(0.01, 1000.0));
    v("dictionary", dictionary,
      options::OneOf{"DICT_4X4_50", "DICT_4X4_100", "DICT_4X4_250", "DICT_5X5_100", "DICT_6X6_100", "DICT_ARUCO_ORIGINAL"});
    v("markers", markers);
  }
  bool isValid(std::string* error) const;  // ids unique, at least one marker
};

class FieldLayout {
 public:
  explicit FieldLayout(FieldLayoutOptions options);

  const FieldLayoutOptions& options() const { return options_; }
  const std::vector<MarkerSpec>& markers() const { return options_.markers; }
  const MarkerSpec* find(int id) const;
  // Index of `id` in markers(), or -1.
  int indexOf(int id) const;
  Eigen::Isometry3d T_field_marker(const MarkerSpec& marker) const;
  // The marker's corners in the field, in ArUco order (top-left, top-right,
  // bottom-right, bottom-left), for a square of half side `half_side_m` (defaults
  // to the marker's own).
  std::array<Eigen::Vector3d, 4> cornersInField(const MarkerSpec& marker, double half_side_m = -1.0) const;

 private:
  FieldLayoutOptions options_;
};

// The marker's own corners in its frame (z = 0) for a side length.
std::array<Eigen::Vector3d, 4> markerCorners(double side_m);

}  // namespace cairn::markers
