cairn_library(sensors
  SOURCES wheel_odometry.cpp scan_preprocessing.cpp
  DEPS cairn::core)
cairn_tests(sensors
  SOURCES wheel_odometry_test.cpp scan_preprocessing_test.cpp
  DEPS cairn::sensors)
