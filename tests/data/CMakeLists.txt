# Tests on the real recordings in ../shared/data (label "data"); each skips (exit 77)
# when the folder is absent.
add_executable(import_counts_test import_counts_test.cpp)
target_link_libraries(import_counts_test PRIVATE Catch2::Catch2 cairn::test_support cairn::bus)
set_target_properties(import_counts_test PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_dependencies(import_counts_test cairn-import)
add_test(NAME "data: cairn-import message counts match the data README" COMMAND import_counts_test
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties("data: cairn-import message counts match the data README" PROPERTIES
  LABELS data SKIP_RETURN_CODE 77)

add_test(NAME "data: raw-odometry baseline reproduces the data README"
  COMMAND ${CMAKE_SOURCE_DIR}/bench/baseline/run.sh --check ${CMAKE_BINARY_DIR}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties("data: raw-odometry baseline reproduces the data README" PROPERTIES
  LABELS data SKIP_RETURN_CODE 77)

add_executable(data_readers_test readers_test.cpp)
target_link_libraries(data_readers_test PRIVATE Catch2::Catch2 cairn::io)
set_target_properties(data_readers_test PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_test(NAME "data: pose graph and relations readers match the data README" COMMAND data_readers_test
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties("data: pose graph and relations readers match the data README" PROPERTIES
  LABELS data SKIP_RETURN_CODE 77)
