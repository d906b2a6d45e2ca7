add_executable(sim_process_test sim_process_test.cpp)
target_link_libraries(sim_process_test PRIVATE cairn::testing_main cairn::test_support cairn::bus)
set_target_properties(sim_process_test PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_dependencies(sim_process_test cairn-sim)
catch_discover_tests(sim_process_test
  TEST_PREFIX "integration: "
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  PROPERTIES LABELS integration RUN_SERIAL TRUE)
