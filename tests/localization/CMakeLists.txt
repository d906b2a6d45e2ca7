cairn_integration_test(localizer_process_test SOURCES localizer_process_test.cpp
  DEPS cairn::bus cairn::lcmtypes NEEDS cairn-localizer cairn-map-export cairn-sim)
