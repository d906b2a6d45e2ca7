cairn_library(core
  SOURCES pose2.cpp grid_map.cpp options.cpp odometry_motion_model.cpp odometry_gate.cpp atomic_file.cpp
  DEPS Eigen3::Eigen yaml-cpp)
cairn_tests(core
  SOURCES pose2_test.cpp grid_map_test.cpp angles_test.cpp options_test.cpp options_check_test.cpp odometry_motion_model_test.cpp odometry_gate_test.cpp atomic_file_test.cpp
  DEPS cairn::core)
