# C++ headers and a Java jar generated from every *.lcm file here, at build time.
file(GLOB CAIRN_LCM_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.lcm)

set(cpp_dir ${CMAKE_BINARY_DIR}/lcmtypes/cpp)
set(java_dir ${CMAKE_BINARY_DIR}/lcmtypes/java)
set(CAIRN_LCM_JAR ${CMAKE_BINARY_DIR}/share/java/lcmtypes_cairn.jar CACHE INTERNAL "")
set(LCM_JAR /usr/share/java/lcm.jar CACHE FILEPATH "lcm.jar from liblcm-java")

set(headers "")
set(java_sources "")
foreach(lcm_file ${CAIRN_LCM_FILES})
  get_filename_component(type ${lcm_file} NAME_WE)
  list(APPEND headers ${cpp_dir}/cairn/${type}.hpp)
  list(APPEND java_sources ${java_dir}/cairn/${type}.java)
endforeach()

add_custom_command(
  OUTPUT ${headers}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${cpp_dir}
  COMMAND lcm-gen --cpp --cpp-hpath ${cpp_dir} ${CAIRN_LCM_FILES}
  DEPENDS ${CAIRN_LCM_FILES}
  COMMENT "lcm-gen: C++ headers")

add_custom_command(
  OUTPUT ${CAIRN_LCM_JAR}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${java_dir}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${java_dir}/classes ${CMAKE_BINARY_DIR}/share/java
  COMMAND lcm-gen --java --jpath ${java_dir} ${CAIRN_LCM_FILES}
  COMMAND ${Java_JAVAC_EXECUTABLE} -nowarn -cp ${LCM_JAR} -d ${java_dir}/classes ${java_sources}
  COMMAND ${Java_JAR_EXECUTABLE} cf ${CAIRN_LCM_JAR} -C ${java_dir}/classes .
  DEPENDS ${CAIRN_LCM_FILES}
  COMMENT "lcm-gen: Java jar for lcm-spy")

# The .lcm texts themselves, for the bus guard and cairn-spy's text mode (libs/bus/lcm_schema.h).
set(CAIRN_LCM_TEXTS_CPP ${CMAKE_BINARY_DIR}/lcmtypes/lcm_schema_texts.cpp CACHE INTERNAL "")
string(REPLACE ";" "," lcm_files_arg "${CAIRN_LCM_FILES}")
add_custom_command(
  OUTPUT ${CAIRN_LCM_TEXTS_CPP}
  COMMAND ${CMAKE_COMMAND} "-DOUT=${CAIRN_LCM_TEXTS_CPP}" "-DFILES=${lcm_files_arg}"
          -P ${CMAKE_SOURCE_DIR}/cmake/EmbedLcmTexts.cmake
  DEPENDS ${CAIRN_LCM_FILES} ${CMAKE_SOURCE_DIR}/cmake/EmbedLcmTexts.cmake
  COMMENT "lcm schemas: embedded .lcm texts"
  VERBATIM)

add_custom_target(cairn_lcmtypes_gen ALL DEPENDS ${headers} ${CAIRN_LCM_JAR} ${CAIRN_LCM_TEXTS_CPP})
add_library(cairn_lcmtypes INTERFACE)
add_dependencies(cairn_lcmtypes cairn_lcmtypes_gen)
target_include_directories(cairn_lcmtypes SYSTEM INTERFACE ${cpp_dir})
target_link_libraries(cairn_lcmtypes INTERFACE PkgConfig::LCM)
add_library(cairn::lcmtypes ALIAS cairn_lcmtypes)
