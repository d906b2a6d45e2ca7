find_package(nlohmann_json REQUIRED)
cairn_process(eval
  SOURCES main.cpp report.cpp
  DEPS cairn::eval cairn::io nlohmann_json::nlohmann_json CLI11::CLI11 spdlog::spdlog)
add_test(NAME "integration: cairn-eval refuses absurd values and zero quaternions with the file and line"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_test.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties("integration: cairn-eval refuses absurd values and zero quaternions with the file and line"
  PROPERTIES LABELS integration)
