find_package(ZLIB REQUIRED)
# The only library that knows about LCM: bus implementations, log files, the process
# runtime and conversions between messages and library types.
cairn_library(bus
  SOURCES bus.cpp command_line.cpp admit_odometry.cpp lcm_schema.cpp lcm_walker.cpp input_guard.cpp ${CAIRN_LCM_TEXTS_CPP} memory_bus.cpp lcm_bus.cpp log_file.cpp log_recorder.cpp runtime.cpp offline_progress.cpp status.cpp msg_conversion.cpp grid_conversion.cpp
  DEPS cairn::core cairn::lcmtypes spdlog::spdlog CLI11::CLI11 ZLIB::ZLIB)
cairn_tests(bus
  SOURCES bus_test.cpp lcm_schema_test.cpp input_guard_test.cpp log_file_test.cpp log_recorder_test.cpp runtime_test.cpp command_line_test.cpp offline_progress_test.cpp msg_conversion_test.cpp grid_conversion_test.cpp
  DEPS cairn::bus)
