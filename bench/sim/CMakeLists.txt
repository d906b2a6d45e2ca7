cairn_process(bench-sim SOURCES bench_sim.cpp DEPS cairn::sim nlohmann_json::nlohmann_json)
find_package(nlohmann_json REQUIRED)
