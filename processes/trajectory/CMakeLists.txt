cairn_process(trajectory
  SOURCES main.cpp pose_log.cpp
  DEPS cairn::eval cairn::io cairn::bus CLI11::CLI11 spdlog::spdlog)
