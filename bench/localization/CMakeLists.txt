find_package(nlohmann_json REQUIRED)
cairn_process(bench-localization SOURCES bench_localization.cpp sim_data.cpp trials.cpp
  DEPS cairn::localizer_maps cairn::localizer_messages cairn::sim nlohmann_json::nlohmann_json CLI11::CLI11)
target_include_directories(cairn-bench-localization PRIVATE ${CMAKE_SOURCE_DIR}/processes/localizer)
