# Tests on the real recordings in CAIRN_DATA_DIR (label "data"). Each exits 77 when the
# folder is absent, which ctest reports as skipped.

# cairn_data_test(NAME "ctest name" COMMAND ...) with the data label and skip code.
function(cairn_data_test)
  cmake_parse_arguments(ARG "" "NAME" "COMMAND" ${ARGN})
  add_test(NAME "data: ${ARG_NAME}" COMMAND ${ARG_COMMAND} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties("data: ${ARG_NAME}" PROPERTIES LABELS data SKIP_RETURN_CODE 77)
endfunction()

# A Catch2 executable with its own main (for the skip), built into tests/.
function(cairn_data_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE Catch2::Catch2 cairn::data_dir ${ARG_DEPS})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
endfunction()

cairn_data_executable(import_counts_test SOURCES import_counts_test.cpp DEPS cairn::test_support cairn::bus)
add_dependencies(import_counts_test cairn-import)
cairn_data_test(NAME "cairn-import message counts match the data README" COMMAND import_counts_test)

cairn_data_executable(data_readers_test SOURCES readers_test.cpp DEPS cairn::io)
cairn_data_test(NAME "pose graph and relations readers match the data README" COMMAND data_readers_test)

cairn_data_test(NAME "raw-odometry baseline reproduces the data README"
  COMMAND ${CMAKE_COMMAND} -E env CAIRN_DATA_DIR=${CAIRN_DATA_DIR}
          ${CMAKE_SOURCE_DIR}/bench/baseline/run.sh --check ${CMAKE_BINARY_DIR})
