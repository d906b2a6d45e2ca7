# cairn-spy: lcm-spy with the cairn types on its classpath, plus a headless --check
# that loads and round-trips every generated class.
set(check_classes ${CMAKE_CURRENT_BINARY_DIR}/classes)
set(CAIRN_SPY_CHECK_JAR ${CMAKE_BINARY_DIR}/share/java/cairn_spy_check.jar)
add_custom_command(
  OUTPUT ${CAIRN_SPY_CHECK_JAR}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${check_classes}
  COMMAND ${Java_JAVAC_EXECUTABLE} -nowarn -cp ${LCM_JAR} -d ${check_classes} ${CMAKE_CURRENT_SOURCE_DIR}/CairnTypeCheck.java
  COMMAND ${Java_JAR_EXECUTABLE} cf ${CAIRN_SPY_CHECK_JAR} -C ${check_classes} .
  DEPENDS CairnTypeCheck.java
  COMMENT "cairn-spy: type check jar")
add_custom_target(cairn_spy_check ALL DEPENDS ${CAIRN_SPY_CHECK_JAR} cairn_lcmtypes_gen)
configure_file(cairn-spy.in ${CMAKE_BINARY_DIR}/bin/cairn-spy @ONLY
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
