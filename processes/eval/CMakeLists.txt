find_package(nlohmann_json REQUIRED)
cairn_process(eval
  SOURCES main.cpp report.cpp
  DEPS cairn::eval cairn::io nlohmann_json::nlohmann_json CLI11::CLI11 spdlog::spdlog)
