find_package(nlohmann_json REQUIRED)
cairn_process(bench-landmarks SOURCES bench_landmarks.cpp
  DEPS cairn::landmarks cairn::eval cairn::io nlohmann_json::nlohmann_json CLI11::CLI11 cairn::data_dir)
target_include_directories(cairn-bench-landmarks PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
