# The log reading and rewriting apart, so that they are unit-tested.
add_library(cairn_calibrate_log STATIC log_input.cpp log_rewrite.cpp)
target_link_libraries(cairn_calibrate_log PUBLIC cairn::calib cairn::bus)
cairn_process(calibrate
  SOURCES main.cpp calibration_session.cpp calibration_loop.cpp apply.cpp mapper_child.cpp
  DEPS cairn_calibrate_log cairn::calib cairn_mapper_node cairn::bus CLI11::CLI11 spdlog::spdlog)
add_dependencies(cairn-calibrate cairn-mapper)
cairn_tests(calibrate SOURCES log_input_test.cpp DEPS cairn_calibrate_log)
