#include "calib/report.h"

#include "calib/svg_plot.h"
#include "calib/synthetic_drive_test.h"
#include "testing/catch.h"

namespace cairn::calib {
namespace {

TEST_CASE("report.json holds the effects with parameters and stddev, before, after and the config patch") {
  testing::TrueModel truth;
  truth.scale_right = 1.01;
  LoopReport report;
  report.declared = testing::declaredModel();
  report.final = calibrate(prepare(testing::syntheticDrive(truth, 60.0), 0.0), report.declared, {});
  report.converged = true;
  const nlohmann::json j = toJson(report);
  REQUIRE(j.at("effects").size() == 1);
  const auto& e = j.at("effects")[0];
  CHECK(e.at("name") == "wheel_radii");
  CHECK(e.at("parameters").at("wheel_radius_right_m").get<double>() == Approx(0.077 * 1.01).epsilon(0.002));
  CHECK(e.at("stddev").at("wheel_radius_right_m").get<double>() > 0.0);
  CHECK(j.at("before").at("odometry_heading_rmse_deg").get<double>() >
        j.at("after").at("odometry_heading_rmse_deg").get<double>());
  CHECK(j.at("config_patch").at("drivers/base.yaml").contains("odometry.wheel_radius_right_m"));
  CHECK(j.at("not_patched").empty());
  CHECK(j.at("significant_effects_remaining") == false);
  const std::string md = toMarkdown(report);
  CHECK(md.find("wheel_radii") != std::string::npos);
  CHECK(configPatchYaml(report.final.effects).find("drivers/base.yaml:\n  odometry.wheel_radius_left_m: ") !=
        std::string::npos);
}

TEST_CASE("an empty patch is valid YAML and plots render with non-finite points left out") {
  CHECK(configPatchYaml({}).find("{}") != std::string::npos);
  ScatterPanel p{"speed_mps", "forward_m", {0.1, 0.2, NAN}, {0.01, -0.02, 0.0}, {0.0, 0.001, 0.0}};
  const std::string svg = renderScatterSvg("t", {p});
  CHECK(svg.rfind("<svg", 0) == 0);
  size_t circles = 0;
  for (size_t at = svg.find("<circle"); at != std::string::npos; at = svg.find("<circle", at + 1)) ++circles;
  CHECK(circles == 4);
}

}  // namespace
}  // namespace cairn::calib
