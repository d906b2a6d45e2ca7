# procman across two hosts: deputies "robot" and "laptop" in their own network
# namespaces joined by a veth pair (multicast routed over it), and the same scenario on
# loopback for machines without namespaces. Exit code 77 means "cannot run here".
foreach(mode netns loopback)
  add_test(NAME "integration: procman two hosts (${mode})"
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/two_hosts_test.sh ${mode} ${CMAKE_BINARY_DIR}/bin
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties("integration: procman two hosts (${mode})" PROPERTIES
    LABELS integration RUN_SERIAL TRUE SKIP_RETURN_CODE 77 TIMEOUT 120)
endforeach()
add_test(NAME "integration: cairn-procman up runs a deployment and stops it on SIGINT"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/up_test.sh ${CMAKE_BINARY_DIR}/bin
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties("integration: cairn-procman up runs a deployment and stops it on SIGINT" PROPERTIES
  LABELS integration RUN_SERIAL TRUE TIMEOUT 60)

cairn_integration_test(mapper_kill_test SOURCES mapper_kill_test.cpp DEPS cairn::bus cairn::mapping
  NEEDS cairn-procman cairn-sim cairn-mapper)
