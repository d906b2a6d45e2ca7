# Small helpers so that every library, test and process is declared the same way.

# cairn_library(NAME SOURCES a.cpp ... DEPS target ...)
# Builds libcairn_<NAME>; headers are included as "<NAME>/<file>.h" from libs/.
function(cairn_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(cairn_${name} STATIC ${ARG_SOURCES})
  target_include_directories(cairn_${name} PUBLIC ${CMAKE_SOURCE_DIR}/libs)
  target_link_libraries(cairn_${name} PUBLIC ${ARG_DEPS})
  add_library(cairn::${name} ALIAS cairn_${name})
endfunction()

# cairn_tests(NAME SOURCES a_test.cpp ... DEPS target ...)
# One Catch2 executable per library; every TEST_CASE becomes a ctest test.
function(cairn_tests name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name}_tests ${ARG_SOURCES})
  target_link_libraries(${name}_tests PRIVATE cairn::testing_main ${ARG_DEPS})
  set_target_properties(${name}_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  # --warn NoTests: an entry whose name CMake mangled (a ';' or an unbalanced '[' in a test
  # case's name splits or merges names) runs no test and so must fail, not pass.
  catch_discover_tests(${name}_tests
    TEST_PREFIX "${name}: "
    EXTRA_ARGS --warn NoTests
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

# cairn_process(NAME SOURCES main.cpp ... DEPS target ...) -> build/bin/cairn-<NAME>
function(cairn_process name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(cairn-${name} ${ARG_SOURCES})
  target_link_libraries(cairn-${name} PRIVATE ${ARG_DEPS})
endfunction()

# cairn_integration_test(NAME SOURCES a.cpp ... DEPS target ... NEEDS cairn-x ... [LABELS ...])
# A Catch2 executable that starts real processes (NEEDS are built first); its test
# cases run one at a time, since they share the machine's multicast and CPU.
function(cairn_integration_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;NEEDS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE cairn::testing_main cairn::test_support ${ARG_DEPS})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  if(ARG_NEEDS)
    add_dependencies(${name} ${ARG_NEEDS})
  endif()
  if(NOT ARG_LABELS)
    set(ARG_LABELS integration)
  endif()
  catch_discover_tests(${name}
    TEST_PREFIX "integration: "
    EXTRA_ARGS --warn NoTests
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    PROPERTIES LABELS "${ARG_LABELS}" RUN_SERIAL TRUE)
endfunction()
