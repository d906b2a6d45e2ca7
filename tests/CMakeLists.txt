# Integration tests: real processes over real LCM (multicast on loopback, ttl=0).
add_executable(record_replay_test record_replay_test.cpp support/process.cpp)
target_link_libraries(record_replay_test PRIVATE cairn::testing_main cairn::bus)
set_target_properties(record_replay_test PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
target_include_directories(record_replay_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(record_replay_test cairn-demo)
catch_discover_tests(record_replay_test
  TEST_PREFIX "integration: "
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  PROPERTIES LABELS integration RUN_SERIAL TRUE
             ENVIRONMENT "CAIRN_BIN_DIR=${CMAKE_BINARY_DIR}/bin;CAIRN_SOURCE_DIR=${CMAKE_SOURCE_DIR}")

add_test(NAME "integration: cairn-spy loads every cairn type" COMMAND ${CMAKE_COMMAND}
  -DSPY=${CMAKE_BINARY_DIR}/bin/cairn-spy -DLCM_DIR=${CMAKE_SOURCE_DIR}/lcmtypes
  -P ${CMAKE_CURRENT_SOURCE_DIR}/spy_check_test.cmake)
set_tests_properties("integration: cairn-spy loads every cairn type" PROPERTIES LABELS integration)

add_test(NAME "integration: bad config and bad flags stop a process with one line"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_test.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties("integration: bad config and bad flags stop a process with one line" PROPERTIES LABELS integration)

# Folders of further integration tests.
cairn_add_subdirectories()
