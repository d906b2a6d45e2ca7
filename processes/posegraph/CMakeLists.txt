# cairn-posegraph: offline optimisation of a g2o / TORO 2D pose graph file.
cairn_process(posegraph
  SOURCES main.cpp
  DEPS cairn::mapping cairn::io CLI11::CLI11 spdlog::spdlog)
add_test(NAME "integration: cairn-posegraph refuses information matrices that are not positive definite, with the line"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_information_test.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties("integration: cairn-posegraph refuses information matrices that are not positive definite, with the line"
  PROPERTIES LABELS integration)
