cairn_process(calibrate
  SOURCES main.cpp calibration_session.cpp calibration_loop.cpp apply.cpp log_input.cpp log_rewrite.cpp mapper_child.cpp
  DEPS cairn::calib cairn_mapper_node cairn::bus CLI11::CLI11 spdlog::spdlog)
add_dependencies(cairn-calibrate cairn-mapper)
