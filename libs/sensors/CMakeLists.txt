cairn_library(sensors
  SOURCES wheel_odometry.cpp
  DEPS cairn::core)
cairn_tests(sensors
  SOURCES wheel_odometry_test.cpp
  DEPS cairn::sensors)
