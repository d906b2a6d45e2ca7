cairn_library(sim
  SOURCES world.cpp occupancy_map.cpp robot_model.cpp lidar_model.cpp inertial_model.cpp route.cpp sonar_model.cpp people.cpp simulator.cpp
  DEPS cairn::core cairn::sensors cairn::io)
cairn_tests(sim
  SOURCES world_test.cpp robot_model_test.cpp lidar_model_test.cpp simulator_test.cpp people_test.cpp
  DEPS cairn::sim)
