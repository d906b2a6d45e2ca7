# Integration tests: real processes over real LCM (multicast on loopback, ttl=0).
add_library(cairn_test_support STATIC support/process.cpp)
target_include_directories(cairn_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(cairn_test_support PRIVATE CAIRN_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                      CAIRN_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
add_library(cairn::test_support ALIAS cairn_test_support)

cairn_integration_test(record_replay_test SOURCES record_replay_test.cpp DEPS cairn::bus NEEDS cairn-demo)

add_test(NAME "integration: cairn-spy loads every cairn type" COMMAND ${CMAKE_COMMAND}
  -DSPY=${CMAKE_BINARY_DIR}/bin/cairn-spy -DLCM_DIR=${CMAKE_SOURCE_DIR}/lcmtypes
  -P ${CMAKE_CURRENT_SOURCE_DIR}/spy_check_test.cmake)
set_tests_properties("integration: cairn-spy loads every cairn type" PROPERTIES LABELS integration)

add_test(NAME "integration: bad config and bad flags stop a process with one line"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_test.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties("integration: bad config and bad flags stop a process with one line" PROPERTIES LABELS integration)

# Folders of further integration tests.
cairn_add_subdirectories()
