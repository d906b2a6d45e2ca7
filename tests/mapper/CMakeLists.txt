add_test(NAME "integration: cairn-mapper offline beats drifting odometry, deterministically"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mapper_offline_test.sh ${CMAKE_BINARY_DIR}/bin
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties("integration: cairn-mapper offline beats drifting odometry, deterministically" PROPERTIES
  LABELS integration TIMEOUT 300)

add_test(NAME "integration: cairn-mapper loop closures in simulation are right against ground truth (99%)"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/loop_closure_precision_test.sh ${CMAKE_BINARY_DIR}/bin
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties("integration: cairn-mapper loop closures in simulation are right against ground truth (99%)"
  PROPERTIES LABELS integration TIMEOUT 300)

add_test(NAME "integration: cairn-mapper de-skews raw sweeps itself, loop closures right against ground truth (99%)"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/loop_closure_precision_test.sh ${CMAKE_BINARY_DIR}/bin "" 120 raw
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties("integration: cairn-mapper de-skews raw sweeps itself, loop closures right against ground truth (99%)"
  PROPERTIES LABELS integration TIMEOUT 300)

cairn_integration_test(mapper_bad_input_test SOURCES mapper_bad_input_test.cpp DEPS cairn::bus
  NEEDS cairn-sim cairn-mapper)

add_test(NAME "integration: cairn-mapper killed with SIGKILL resumes from its last checkpoint"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mapper_resume_test.sh ${CMAKE_BINARY_DIR}/bin
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties("integration: cairn-mapper killed with SIGKILL resumes from its last checkpoint" PROPERTIES
  LABELS integration TIMEOUT 300)

add_test(NAME "integration: cairn-mapper keeps people walking by out of its map, and one standing in it"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mapper_people_test.sh ${CMAKE_BINARY_DIR}/bin
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties("integration: cairn-mapper keeps people walking by out of its map, and one standing in it"
  PROPERTIES LABELS integration TIMEOUT 300)
