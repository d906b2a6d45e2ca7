# cairn-spy: lcm-spy with the cairn types on its classpath, a headless --check that loads
# and round-trips every generated class, and cairn-spy-text behind `cairn-spy list|echo|hz`.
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

find_package(nlohmann_json REQUIRED)
add_library(cairn_spy_text STATIC message_json.cpp)
target_include_directories(cairn_spy_text PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cairn_spy_text PUBLIC cairn::bus nlohmann_json::nlohmann_json)
cairn_process(spy-text SOURCES spy_main.cpp DEPS cairn_spy_text)
cairn_tests(spy SOURCES message_json_test.cpp DEPS cairn_spy_text)
