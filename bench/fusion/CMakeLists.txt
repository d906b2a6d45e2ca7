find_package(nlohmann_json REQUIRED)
cairn_process(bench-fusion
  SOURCES bench_fusion.cpp tracks.cpp log_runs.cpp estimates.cpp sim_bench.cpp husky_bench.cpp speed_bench.cpp
  DEPS cairn::fusion_messages cairn::bus cairn::sim nlohmann_json::nlohmann_json cairn::data_dir)
