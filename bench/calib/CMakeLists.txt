find_package(nlohmann_json REQUIRED)
cairn_process(bench-calib SOURCES bench_calib.cpp DEPS nlohmann_json::nlohmann_json CLI11::CLI11)
add_dependencies(cairn-bench-calib cairn-sim cairn-calibrate cairn-mapper)
