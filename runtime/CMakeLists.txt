file(READ lua/scene_test.lua TETHER_SCENE_TEST_LUA)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS lua/scene_test.lua)
configure_file(lua/scene_test_source.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/scene_test_source.cpp @ONLY)

add_library(tether_runtime STATIC
  core/particles.cpp
  core/constraint_batch.cpp
  core/contacts.cpp
  core/world.cpp
  core/world_draw.cpp
  plugins/plugin_catalog.cpp
  lua/lua_schema.cpp
  lua/lua_world.cpp
  lua/lua_host.cpp
  lua/lua_render.cpp
  bench/reference_cloth_loop.cpp
  render/gl_context.cpp
  render/frame_renderer.cpp
  render/png.cpp
  render/camera.cpp
  render/scene_capture.cpp
  render/scene_mesh.cpp
  render/scene_pass.cpp
  render/inspector_panel.cpp
  render/snapshot.cpp
  render/film_strip.cpp
  render/plot.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/scene_test_source.cpp)
target_include_directories(tether_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tether_runtime PUBLIC Tether::plugin_api PkgConfig::LUA ${CMAKE_DL_LIBS})
# Pictures (render/): Dear ImGui (a static library, linked here once, never
# into plugins) drawn by its prebuilt OpenGL3 backend into an EGL context
# with no window; PNG by stb.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
target_link_libraries(tether_runtime PUBLIC PkgConfig::IMGUI PkgConfig::STB OpenGL::OpenGL OpenGL::EGL)

add_executable(tether cli/main.cpp cli/options.cpp cli/run_command.cpp cli/run_pictures.cpp cli/test_command.cpp cli/plugins_command.cpp)
target_link_libraries(tether PRIVATE tether_runtime)
# Plugins are opened at run time, so building `tether` builds them too.
add_dependencies(tether verlet stick pin box_world plane)
install(TARGETS tether RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The scene library sits at the same place relative to the executable in the
# build tree as after install.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/tether)
file(CREATE_LINK ${CMAKE_SOURCE_DIR}/scripts ${CMAKE_BINARY_DIR}/${TETHER_SCRIPT_DIR_REL} SYMBOLIC)
