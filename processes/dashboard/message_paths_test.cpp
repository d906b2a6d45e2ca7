#include "message_paths.h"

#include <algorithm>

#include "cairn/fusion_status_t.hpp"
#include "cairn/odometry_estimate_t.hpp"
#include "cairn/path_t.hpp"
#include "plot_sampler.h"
#include "testing/catch.h"

namespace cairn::dashboard {
namespace {

const bus::LcmStruct& schema(const std::string& name) { return *bus::LcmSchemas::cairn().byName(name); }

template <class Msg> std::vector<uint8_t> encode(const Msg& msg) {
  std::vector<uint8_t> bytes(static_cast<size_t>(msg.getEncodedSize()));
  msg.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return bytes;
}

bool contains(const std::vector<std::string>& v, const std::string& s) { return std::find(v.begin(), v.end(), s) != v.end(); }

}  // namespace

TEST_CASE("the numeric fields of a type are listed by path, long arrays by their first elements") {
  const FieldList odometry = numericFields(schema("odometry_estimate_t"));
  CHECK(contains(odometry.paths, "vx_mps"));
  CHECK(contains(odometry.paths, "yaw_rate_radps"));
  CHECK(contains(odometry.paths, "covariance[7]"));
  CHECK_FALSE(contains(odometry.paths, "covariance[8]"));
  CHECK_FALSE(contains(odometry.paths, "frame_id"));  // a string
  CHECK(contains(odometry.arrays, "covariance[64]"));
  const FieldList path = numericFields(schema("path_t"));
  CHECK(contains(path.paths, "poses[0].x_m"));
  CHECK_FALSE(contains(path.paths, "poses[1].x_m"));  // variable length: the first only
  CHECK(contains(path.arrays, "poses[num_poses]"));
  const FieldList grid = numericFields(schema("occupancy_grid_t"));
  CHECK_FALSE(contains(grid.paths, "data[0]"));  // bytes are not plotted
  CHECK(contains(grid.paths, "resolution_m"));
}

TEST_CASE("a typed path is checked against the schema") {
  std::string error;
  CHECK(isNumericPath(schema("odometry_estimate_t"), "covariance[63]", &error));
  CHECK_FALSE(isNumericPath(schema("odometry_estimate_t"), "covariance[64]", &error));
  CHECK(error == "covariance has 64 elements");
  CHECK_FALSE(isNumericPath(schema("odometry_estimate_t"), "covariance", &error));
  CHECK_FALSE(isNumericPath(schema("odometry_estimate_t"), "twist", &error));
  CHECK(error == "no field 'twist' in odometry_estimate_t");
  CHECK_FALSE(isNumericPath(schema("odometry_estimate_t"), "filter", &error));
  CHECK(isNumericPath(schema("fusion_status_t"), "inputs[12].mean_nis", &error));
  CHECK_FALSE(isNumericPath(schema("fusion_status_t"), "inputs[0]", &error));
  CHECK_FALSE(isNumericPath(schema("fusion_status_t"), "inputs[0].mean_nis.x", &error));
  CHECK_FALSE(isNumericPath(schema("occupancy_grid_t"), "data[0]", &error));
}

TEST_CASE("the numeric leaves of a walked message come with their paths") {
  cairn::path_t path{};
  path.frame_id = "map";
  path.num_poses = 2;
  path.poses.resize(2);
  path.poses[1].x_m = 4.5;
  const auto bytes = encode(path);
  std::map<std::string, double> leaves;
  NumericLeaves visitor([&](const std::string& p, double v) { leaves[p] = v; });
  REQUIRE(bus::walkLcm(bus::LcmSchemas::cairn(), bytes.data(), bytes.size(), &visitor).ok());
  CHECK(leaves.at("poses[1].x_m") == 4.5);
  CHECK(leaves.count("poses[0].yaw_rad"));
  CHECK(leaves.at("num_poses") == 2);
  CHECK(leaves.size() == 2 + 2 * 3);  // utime, num_poses, and x, y, yaw of each pose
}

TEST_CASE("a page's plot gets the picked fields stamped with the message time") {
  PlotSampler plots(2);
  std::string error;
  REQUIRE(plots.add(7, {"ODOM_ESTIMATE", "vx_mps"}, "odometry_estimate_t", &error));
  REQUIRE(plots.add(7, {"ODOM_ESTIMATE", "covariance[0]"}, "odometry_estimate_t", &error));
  CHECK_FALSE(plots.add(7, {"ODOM_ESTIMATE", "vy_mps"}, "odometry_estimate_t", &error));
  CHECK(error == "at most 2 series per page");
  CHECK_FALSE(plots.add(8, {"ODOM_ESTIMATE", "twist"}, "odometry_estimate_t", &error));
  CHECK_FALSE(plots.add(8, {"QUIET", "x"}, "", &error));
  CHECK(plots.wants("ODOM_ESTIMATE"));
  cairn::odometry_estimate_t msg{};
  msg.frame_id = msg.child_frame_id = msg.filter = "";
  for (int i = 0; i < 3; ++i) {
    msg.utime = 1'000'000 * (i + 1);
    msg.vx_mps = 0.1 * i;
    const auto bytes = encode(msg);
    plots.onMessage("ODOM_ESTIMATE", 0, bytes.data(), static_cast<int>(bytes.size()));
  }
  const auto frames = plots.takeFrames();
  REQUIRE(frames.size() == 1);
  CHECK(frames[0].first == 7);
  CHECK(frames[0].second.find("vx_mps") != std::string::npos);
  CHECK(plots.takeFrames().empty());  // nothing new
  CHECK(plots.removeSession(7).size() == 2);
  CHECK_FALSE(plots.wants("ODOM_ESTIMATE"));
}

}  // namespace cairn::dashboard
