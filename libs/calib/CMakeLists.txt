# The closed-loop calibrator: residuals of the declared model against a SLAM reference,
# their causes, an effect library, joint re-estimation in Ceres, and the report.
find_package(Ceres REQUIRED)
find_package(nlohmann_json REQUIRED)

cairn_library(calib
  SOURCES
    calib_data.cpp wheel_effects.cpp sensor_effects.cpp model.cpp windows.cpp estimator.cpp diagnosis.cpp
    calibrator.cpp selection.cpp heldout.cpp slip_region.cpp scan_residuals.cpp scan_effects.cpp truth_metrics.cpp
    svg_plot.cpp report.cpp deskew.cpp patch.cpp transfer.cpp observability.cpp sweep_profile.cpp
  DEPS cairn::core cairn::sensors cairn::io cairn::eval Ceres::ceres Eigen3::Eigen nlohmann_json::nlohmann_json)
cairn_tests(calib
  SOURCES calib_data_test.cpp deskew_test.cpp effects_test.cpp calibrator_test.cpp report_test.cpp scan_residuals_test.cpp
    scan_effects_test.cpp patch_test.cpp observability_test.cpp sweep_profile_test.cpp
  DEPS cairn::calib)
