# Integration tests: real processes over real LCM (multicast on loopback, ttl=0).
add_library(cairn_test_support STATIC support/process.cpp)
target_include_directories(cairn_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(cairn_test_support PRIVATE CAIRN_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                      CAIRN_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
add_library(cairn::test_support ALIAS cairn_test_support)

add_executable(record_replay_test record_replay_test.cpp)
target_link_libraries(record_replay_test PRIVATE cairn::testing_main cairn::test_support cairn::bus)
set_target_properties(record_replay_test PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_dependencies(record_replay_test cairn-demo)
catch_discover_tests(record_replay_test
  TEST_PREFIX "integration: "
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  PROPERTIES LABELS integration RUN_SERIAL TRUE)

add_test(NAME "integration: cairn-spy loads every cairn type" COMMAND ${CMAKE_COMMAND}
  -DSPY=${CMAKE_BINARY_DIR}/bin/cairn-spy -DLCM_DIR=${CMAKE_SOURCE_DIR}/lcmtypes
  -P ${CMAKE_CURRENT_SOURCE_DIR}/spy_check_test.cmake)
set_tests_properties("integration: cairn-spy loads every cairn type" PROPERTIES LABELS integration)

add_test(NAME "integration: bad config and bad flags stop a process with one line"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_test.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties("integration: bad config and bad flags stop a process with one line" PROPERTIES LABELS integration)

# Folders of further integration tests.
cairn_add_subdirectories()
