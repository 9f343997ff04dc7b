file(READ lua/scene_test.lua TETHER_SCENE_TEST_LUA)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS lua/scene_test.lua)
configure_file(lua/scene_test_source.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/scene_test_source.cpp @ONLY)

add_library(tether_runtime STATIC
  core/particles.cpp
  core/constraint_batch.cpp
  core/contacts.cpp
  core/world.cpp
  plugins/plugin_catalog.cpp
  lua/lua_schema.cpp
  lua/lua_world.cpp
  lua/lua_host.cpp
  lua/lua_obj.cpp
  bench/reference_cloth_loop.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/scene_test_source.cpp)
target_include_directories(tether_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tether_runtime PUBLIC Tether::plugin_api PkgConfig::LUA ${CMAKE_DL_LIBS} PRIVATE tether_shapes)

add_executable(tether cli/main.cpp cli/run_command.cpp cli/test_command.cpp cli/plugins_command.cpp)
target_link_libraries(tether PRIVATE tether_runtime)
# Plugins are opened at run time, so building `tether` builds them too.
add_dependencies(tether verlet stick pin box_world plane ccd_world)
install(TARGETS tether RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The scene library sits at the same place relative to the executable in the
# build tree as after install.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/tether)
file(CREATE_LINK ${CMAKE_SOURCE_DIR}/scripts ${CMAKE_BINARY_DIR}/${TETHER_SCRIPT_DIR_REL} SYMBOLIC)
