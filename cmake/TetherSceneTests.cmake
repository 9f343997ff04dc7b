# tether_add_scene_tests(DIR [TETHER exe] [WORKING_DIRECTORY dir] [PREFIX name]
#                        [PLUGIN_PATH dir...] [LABELS label...])
#
# Registers every *_test.lua below DIR as one CTest test running
# `tether test FILE`, so `ctest -j` runs scene files in parallel. TETHER
# defaults to Tether's executable (in Tether's own build, or the installed
# one found by find_package(Tether)); WORKING_DIRECTORY to the top source
# directory; PLUGIN_PATH, prepended to TETHER_PLUGIN_PATH, to this build's
# plugin directory, where tether_add_plugin puts plugins. LABELS are CTest
# labels for every test (so `ctest -LE stress` can leave a slow set out).
function(tether_add_scene_tests dir)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "TETHER;WORKING_DIRECTORY;PREFIX" "PLUGIN_PATH;LABELS")
  if(NOT arg_TETHER)
    set(arg_TETHER $<TARGET_FILE:Tether::tether>)
  endif()
  if(NOT arg_WORKING_DIRECTORY)
    set(arg_WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  endif()
  if(NOT arg_PREFIX)
    set(arg_PREFIX scene)
  endif()
  if(NOT arg_PLUGIN_PATH)
    set(arg_PLUGIN_PATH ${TETHER_PLUGIN_OUTPUT_DIR})
  endif()
  set(environment)
  list(REVERSE arg_PLUGIN_PATH)  # each is prepended: the first given ends up first
  foreach(plugin_dir IN LISTS arg_PLUGIN_PATH)
    list(APPEND environment TETHER_PLUGIN_PATH=path_list_prepend:${plugin_dir})
  endforeach()
  get_filename_component(dir ${dir} ABSOLUTE)
  file(GLOB_RECURSE files CONFIGURE_DEPENDS ${dir}/*_test.lua)
  foreach(file IN LISTS files)
    file(RELATIVE_PATH name ${dir} ${file})
    add_test(NAME ${arg_PREFIX}/${name} COMMAND ${arg_TETHER} test ${file}
             WORKING_DIRECTORY ${arg_WORKING_DIRECTORY})
    set_tests_properties(${arg_PREFIX}/${name} PROPERTIES ENVIRONMENT_MODIFICATION "${environment}")
    if(arg_LABELS)
      set_tests_properties(${arg_PREFIX}/${name} PROPERTIES LABELS "${arg_LABELS}")
    endif()
  endforeach()
endfunction()
