cairn_process(logger SOURCES main.cpp DEPS cairn::bus spdlog::spdlog)
