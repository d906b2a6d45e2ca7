cairn_integration_test(logger_test SOURCES logger_test.cpp DEPS cairn::bus NEEDS cairn-logger)
