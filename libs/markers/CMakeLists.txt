# ArUco-marker localization: camera model, field layout, rendering, detection,
# analytical and learned localizers (OpenCV ml learners, a small CNN), Bayesian optimisation, datasets, and the
# filter that fuses marker poses with odometry (and the odometry model the simulator uses). Pure C++ on
# OpenCV (core, imgproc, calib3d, aruco from contrib, ml); no bus.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d aruco ml)
cairn_library(markers
  SOURCES camera_model.cpp field_layout.cpp aruco_dictionary.cpp image_effects.cpp marker_renderer.cpp
          marker_detector.cpp localization.cpp setup.cpp metrics.cpp regressor.cpp cnn.cpp learned_model.cpp bayes_opt.cpp dataset.cpp pose_gate.cpp
          odometry_filter.cpp odometry_model.cpp
  DEPS cairn::core ${OpenCV_LIBS})
target_include_directories(cairn_markers SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
cairn_tests(markers
  SOURCES round_trip_test.cpp learned_test.cpp regressor_test.cpp cnn_test.cpp bad_input_test.cpp odometry_filter_test.cpp
  DEPS cairn::markers)
