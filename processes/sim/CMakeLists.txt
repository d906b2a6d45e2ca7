cairn_process(sim SOURCES main.cpp sim_publisher.cpp DEPS cairn::sim cairn::bus)
