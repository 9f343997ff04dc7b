# tether_add_plugin(NAME KINDS kind... SOURCES file...)
#
# Builds a loadable Tether plugin NAME.so with a manifest NAME.kinds listing
# the kinds it registers. The host reads manifests to find which library
# provides a kind, so it opens only the plugins a scene names, and checks on
# opening that the library registers exactly these kinds.
#
# One definition serves Tether's own build and projects that use the
# installed package (find_package(Tether)): the plugin is built into
# <build>/lib/tether/plugins, the layout of an install prefix (point
# TETHER_PLUGIN_PATH there to load it), and `cmake --install` puts it into
# <prefix>/lib/tether/plugins.
set(TETHER_PLUGIN_DIR_REL lib/tether/plugins)
set(TETHER_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/${TETHER_PLUGIN_DIR_REL})

function(tether_add_plugin name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "KINDS;SOURCES")
  if(NOT arg_KINDS OR NOT arg_SOURCES)
    message(FATAL_ERROR "tether_add_plugin(${name}): KINDS and SOURCES are required")
  endif()
  add_library(${name} MODULE ${arg_SOURCES})
  # Only the two TETHER_PLUGIN() entry points are exported, so plugins never
  # see each other's symbols.
  set_target_properties(${name} PROPERTIES
    PREFIX ""
    LIBRARY_OUTPUT_DIRECTORY ${TETHER_PLUGIN_OUTPUT_DIR}
    C_VISIBILITY_PRESET hidden
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  target_link_libraries(${name} PRIVATE Tether::plugin_api)
  list(JOIN arg_KINDS "\n" manifest)
  file(GENERATE OUTPUT ${TETHER_PLUGIN_OUTPUT_DIR}/${name}.kinds CONTENT "${manifest}\n")
  install(TARGETS ${name} LIBRARY DESTINATION ${TETHER_PLUGIN_DIR_REL})
  install(FILES ${TETHER_PLUGIN_OUTPUT_DIR}/${name}.kinds DESTINATION ${TETHER_PLUGIN_DIR_REL})
endfunction()
