find_package(nlohmann_json REQUIRED)
# The map subcommand's ground truth can be a cairn-sim world, rasterised as the localizer's
# tests and cairn-map-export do (processes/localizer/world_map.h).
cairn_process(eval
  SOURCES main.cpp report.cpp map_command.cpp map_report.cpp
  DEPS cairn::eval cairn::io cairn::localizer_maps nlohmann_json::nlohmann_json CLI11::CLI11 spdlog::spdlog)
add_test(NAME "integration: cairn-eval refuses absurd values and zero quaternions with the file and line"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_test.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties("integration: cairn-eval refuses absurd values and zero quaternions with the file and line"
  PROPERTIES LABELS integration)
add_test(NAME "integration: cairn-eval map scores a rasterised world against itself and refuses bad maps and options"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/map_cli_test.sh ${CMAKE_BINARY_DIR}/bin ${CMAKE_SOURCE_DIR})
set_tests_properties("integration: cairn-eval map scores a rasterised world against itself and refuses bad maps and options"
  PROPERTIES LABELS integration)
