find_package(nlohmann_json REQUIRED)
cairn_process(bench-soak SOURCES soak.cpp soak_report.cpp
  DEPS cairn::bus cairn::test_support CLI11::CLI11 nlohmann_json::nlohmann_json)
target_include_directories(cairn-bench-soak PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
