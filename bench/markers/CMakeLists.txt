find_package(nlohmann_json REQUIRED)
cairn_process(bench-markers SOURCES bench_markers.cpp bench_common.cpp DEPS cairn::markers nlohmann_json::nlohmann_json CLI11::CLI11)
cairn_process(bench-markers-grids SOURCES bench_grids.cpp bench_common.cpp DEPS cairn::markers nlohmann_json::nlohmann_json CLI11::CLI11)
cairn_process(bench-markers-fusion SOURCES bench_fusion.cpp DEPS cairn::markers nlohmann_json::nlohmann_json CLI11::CLI11)
