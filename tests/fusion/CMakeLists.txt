add_executable(fusion_process_test fusion_process_test.cpp)
target_link_libraries(fusion_process_test PRIVATE cairn::testing_main cairn::test_support cairn::bus)
set_target_properties(fusion_process_test PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_dependencies(fusion_process_test cairn-fusion cairn-sim)
catch_discover_tests(fusion_process_test
  TEST_PREFIX "integration: fusion: "
  EXTRA_ARGS --warn NoTests
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  PROPERTIES LABELS integration RUN_SERIAL TRUE)

# robot_localization's Husky bag (label data; skipped when CAIRN_DATA_DIR is absent).
add_executable(fusion_husky_test husky_test.cpp)
target_link_libraries(fusion_husky_test PRIVATE Catch2::Catch2 cairn::test_support cairn::bus cairn::data_dir)
set_target_properties(fusion_husky_test PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_dependencies(fusion_husky_test cairn-fusion cairn-import)
add_test(NAME "data: fusion: EKF and UKF on the Husky bag end where robot_localization's do"
  COMMAND fusion_husky_test WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties("data: fusion: EKF and UKF on the Husky bag end where robot_localization's do"
  PROPERTIES LABELS data SKIP_RETURN_CODE 77)
