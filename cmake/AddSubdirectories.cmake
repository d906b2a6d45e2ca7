# cairn_add_subdirectories(): add every direct child folder that has a CMakeLists.txt,
# so that a new process or test folder needs no edit of its parent. Folder names in
# CAIRN_EXCLUDE (a ;-list) are left out, for building part of a tree under work.
set(CAIRN_EXCLUDE "" CACHE STRING "folder names under libs/, processes/, tests/ to leave out of the build")
function(cairn_add_subdirectories)
  file(GLOB children RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
  list(SORT children)
  foreach(child ${children})
    get_filename_component(dir ${child} DIRECTORY)
    if(NOT dir IN_LIST CAIRN_EXCLUDE)
      add_subdirectory(${dir})
    endif()
  endforeach()
endfunction()
