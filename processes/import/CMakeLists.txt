cairn_process(import
  SOURCES main.cpp import_sink.cpp progress.cpp to_msg.cpp summary.cpp bag_import.cpp carmen_import.cpp mines_import.cpp
  DEPS cairn::io cairn::bus CLI11::CLI11 spdlog::spdlog)
