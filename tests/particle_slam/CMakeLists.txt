add_test(NAME "integration: particle_slam offline RBPF beats drifting odometry, deterministically"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/rbpf_offline_test.sh ${CMAKE_BINARY_DIR}/bin
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties("integration: particle_slam offline RBPF beats drifting odometry, deterministically" PROPERTIES
  LABELS integration TIMEOUT 300)
