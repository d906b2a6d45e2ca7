cairn_process(demo SOURCES main.cpp DEPS cairn::bus)
