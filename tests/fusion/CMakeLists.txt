add_executable(fusion_process_test fusion_process_test.cpp)
target_link_libraries(fusion_process_test PRIVATE cairn::testing_main cairn::test_support cairn::bus)
set_target_properties(fusion_process_test PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_dependencies(fusion_process_test cairn-fusion cairn-sim)
catch_discover_tests(fusion_process_test
  TEST_PREFIX "integration: fusion: "
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  PROPERTIES LABELS integration RUN_SERIAL TRUE)
