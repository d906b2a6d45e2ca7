# cairn-posegraph: offline optimisation of a g2o / TORO 2D pose graph file.
cairn_process(posegraph
  SOURCES main.cpp
  DEPS cairn::mapping cairn::io CLI11::CLI11 spdlog::spdlog)
