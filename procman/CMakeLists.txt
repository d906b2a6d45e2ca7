# The process manager: control/ is a plain library (spawn, watch, restart, stop, the
# deputy's and sheriff's logic) with no bus; nodes/ puts them on LCM; the mains are thin.
add_library(cairn_procman_control STATIC
  control/command_spec.cpp control/output_buffer.cpp control/restart_policy.cpp control/child_process.cpp
  control/managed_command.cpp control/lcm_url.cpp control/deputy.cpp control/deployment.cpp control/sheriff.cpp)
target_include_directories(cairn_procman_control PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cairn_procman_control PUBLIC cairn::core)
add_library(cairn::procman_control ALIAS cairn_procman_control)
cairn_tests(procman
  SOURCES control/command_spec_test.cpp control/child_process_test.cpp control/managed_command_test.cpp control/restart_policy_test.cpp
          control/deputy_test.cpp control/lcm_url_test.cpp control/deployment_test.cpp control/sheriff_test.cpp
  DEPS cairn::procman_control)

add_library(cairn_procman_nodes STATIC nodes/procman_messages.cpp nodes/deputy_node.cpp nodes/sheriff_node.cpp)
target_include_directories(cairn_procman_nodes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cairn_procman_nodes PUBLIC cairn::procman_control cairn::bus)
add_library(cairn::procman_nodes ALIAS cairn_procman_nodes)

cairn_process(deputy SOURCES deputy/main.cpp DEPS cairn::procman_nodes)
cairn_process(sheriff SOURCES sheriff/main.cpp DEPS cairn::procman_nodes)
cairn_process(procman SOURCES up/main.cpp DEPS cairn::procman_nodes)
