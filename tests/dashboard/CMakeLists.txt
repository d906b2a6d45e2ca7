find_package(ZLIB REQUIRED)
cairn_integration_test(dashboard_browser_test SOURCES dashboard_browser_test.cpp DEPS cairn::bus ZLIB::ZLIB
  NEEDS cairn-dashboard cairn-sim cairn-procman cairn-logger LABELS "integration;browser")
find_package(Boost 1.74 REQUIRED)
cairn_integration_test(dashboard_token_test SOURCES dashboard_token_test.cpp DEPS cairn::bus Boost::headers
  NEEDS cairn-dashboard)
