# cairn-mapper --save-state / --load-state over a simulated log (libs/mapping/map_state.h).
add_test(NAME "integration: cairn-mapper saves its state, reloads it to the same map and continues mapping"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mapper_state_test.sh ${CMAKE_BINARY_DIR}/bin
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties("integration: cairn-mapper saves its state, reloads it to the same map and continues mapping"
  PROPERTIES LABELS integration TIMEOUT 300 RUN_SERIAL TRUE)
