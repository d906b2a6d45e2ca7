find_package(ZLIB REQUIRED)
add_executable(dashboard_browser_test dashboard_browser_test.cpp)
target_link_libraries(dashboard_browser_test PRIVATE cairn::testing_main cairn::test_support cairn::bus ZLIB::ZLIB)
set_target_properties(dashboard_browser_test PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_dependencies(dashboard_browser_test cairn-dashboard cairn-sim)
catch_discover_tests(dashboard_browser_test
  TEST_PREFIX "browser: "
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  PROPERTIES LABELS "integration;browser" RUN_SERIAL TRUE)
