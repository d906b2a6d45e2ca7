cairn_integration_test(sim_process_test SOURCES sim_process_test.cpp DEPS cairn::bus NEEDS cairn-sim)
