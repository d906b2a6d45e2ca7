# cairn-posegraph on a hand-written graph and bad files (always), and on the SE-Sync
# benchmark graphs in CAIRN_DATA_DIR (label data; skipped when the folder is absent).
add_test(NAME "integration: cairn-posegraph optimises a small graph and refuses bad files"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/posegraph_test.sh small ${CMAKE_BINARY_DIR}/bin)
set_tests_properties("integration: cairn-posegraph optimises a small graph and refuses bad files"
  PROPERTIES LABELS integration)
add_test(NAME "data: cairn-posegraph reaches SE-Sync's optimum on intel and CSAIL"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/posegraph_test.sh data ${CMAKE_BINARY_DIR}/bin ${CAIRN_DATA_DIR})
set_tests_properties("data: cairn-posegraph reaches SE-Sync's optimum on intel and CSAIL"
  PROPERTIES LABELS data SKIP_RETURN_CODE 77)
