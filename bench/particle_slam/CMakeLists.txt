find_package(nlohmann_json REQUIRED)
cairn_process(bench-rbpf SOURCES bench_rbpf.cpp
  DEPS cairn::particle_slam cairn_mapper_node cairn::io cairn::bus nlohmann_json::nlohmann_json)
target_include_directories(cairn-bench-rbpf PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
