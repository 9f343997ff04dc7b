# tether_add_scene_tests(DIR [TETHER exe] [WORKING_DIRECTORY dir] [PREFIX name])
#
# Registers every *_test.lua below DIR as one CTest test running
# `tether test FILE`, so `ctest -j` runs scene files in parallel.
function(tether_add_scene_tests dir)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "TETHER;WORKING_DIRECTORY;PREFIX" "")
  if(NOT arg_TETHER)
    set(arg_TETHER $<TARGET_FILE:tether>)
  endif()
  if(NOT arg_WORKING_DIRECTORY)
    set(arg_WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  endif()
  if(NOT arg_PREFIX)
    set(arg_PREFIX scene)
  endif()
  get_filename_component(dir ${dir} ABSOLUTE)
  file(GLOB_RECURSE files CONFIGURE_DEPENDS ${dir}/*_test.lua)
  foreach(file IN LISTS files)
    file(RELATIVE_PATH name ${dir} ${file})
    add_test(NAME ${arg_PREFIX}/${name} COMMAND ${arg_TETHER} test ${file}
             WORKING_DIRECTORY ${arg_WORKING_DIRECTORY})
  endforeach()
endfunction()
