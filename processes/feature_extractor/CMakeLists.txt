cairn_process(feature-extractor
  SOURCES main.cpp
  DEPS cairn::sensors cairn::bus CLI11::CLI11 spdlog::spdlog)
