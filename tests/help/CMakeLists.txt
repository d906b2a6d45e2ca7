add_test(NAME "integration: every cairn program's --help names it and lists only flags it parses"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/help_test.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties("integration: every cairn program's --help names it and lists only flags it parses"
  PROPERTIES LABELS integration)
