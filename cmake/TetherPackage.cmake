# The installed CMake package: find_package(Tether) gives plugin projects
# Tether::plugin_api (the ABI header), Tether::tether (the installed
# executable, which runs their scene tests) and the two functions
# tether_add_plugin and tether_add_scene_tests, the very files this build uses.
include(CMakePackageConfigHelpers)

install(TARGETS tether_plugin_api EXPORT TetherTargets)
install(EXPORT TetherTargets NAMESPACE Tether:: DESTINATION ${TETHER_CMAKE_DIR_REL})
configure_package_config_file(cmake/TetherConfig.cmake.in ${CMAKE_BINARY_DIR}/TetherConfig.cmake
  INSTALL_DESTINATION ${TETHER_CMAKE_DIR_REL})
# 0.x: a new minor version may change the ABI (TETHER_ABI_VERSION).
write_basic_package_version_file(${CMAKE_BINARY_DIR}/TetherConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${CMAKE_BINARY_DIR}/TetherConfig.cmake
  ${CMAKE_BINARY_DIR}/TetherConfigVersion.cmake
  cmake/TetherPlugin.cmake
  cmake/TetherSceneTests.cmake
  DESTINATION ${TETHER_CMAKE_DIR_REL})
