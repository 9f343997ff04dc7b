cmake_minimum_required(VERSION 3.25)
project(Tether VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TETHER_NATIVE "Optimise for this machine's CPU (-march=native)" ON)
option(TETHER_TESTS "Build the tests and benchmarks" ON)
option(TETHER_SANITIZE "Instrument everything (runtime, plugins, tests) with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(TETHER_NATIVE)
  add_compile_options($<$<CONFIG:Release>:-march=native>)
endif()
add_compile_options(-Wall -Wextra)
option(TETHER_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; implies TETHER_SANITIZE)" OFF)
if(TETHER_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TETHER_FUZZ needs clang (libFuzzer): CC=clang CXX=clang++ cmake -DTETHER_FUZZ=ON ...")
  endif()
  set(TETHER_SANITIZE ON)
  # Coverage for the fuzzer to follow, in everything it reaches (plugins too).
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(TETHER_SANITIZE)
  # Global, so plugins (MODULE libraries opened by dlopen) are instrumented
  # too; they find the sanitizer runtime in the executable that opens them.
  # Undefined behaviour stops the process, as a memory error does, so no
  # finding scrolls past in a passing test.
  set(sanitize_flags -fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_compile_options(${sanitize_flags})
  add_link_options(${sanitize_flags})
endif()

option(TETHER_TSAN "Instrument everything with ThreadSanitizer (the coloured solver's threads)" OFF)
if(TETHER_TSAN)
  if(TETHER_SANITIZE)
    message(FATAL_ERROR "TETHER_TSAN and TETHER_SANITIZE (or TETHER_FUZZ) exclude each other: use two build trees")
  endif()
  # Global for the same reason as above: plugins run on the pool's threads.
  add_compile_options(-fsanitize=thread)
  add_link_options(-fsanitize=thread)
endif()

include(GNUInstallDirs)
# Same layout in the build tree and under an install prefix, so the
# executable and the Lua module find plugins and the scene library relative
# to themselves. The plugin directory is set by TetherPlugin.cmake, which
# plugin projects share.
set(TETHER_BIN_DIR_REL ${CMAKE_INSTALL_BINDIR})
set(TETHER_LUA_DIR_REL lib/lua/5.4)
set(TETHER_SCRIPT_DIR_REL share/tether/scripts)
set(TETHER_CMAKE_DIR_REL lib/cmake/Tether)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${TETHER_BIN_DIR_REL})

find_package(PkgConfig REQUIRED)
pkg_check_modules(LUA REQUIRED IMPORTED_TARGET lua5.4)
# Lua built as C++ (Debian's liblua5.4-c++), for the programs that embed Lua:
# a Lua error is then a C++ exception, so the C++ frames it leaves (the
# bindings' strings and vectors) are destroyed; C Lua's longjmp skips their
# destructors, which leaks and is undefined behaviour.
pkg_check_modules(LUA_CXX REQUIRED IMPORTED_TARGET lua5.4-c++)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(ccd CONFIG REQUIRED)

# What a plugin compiles against: the ABI header, and no warning for the
# optional kind fields it leaves out (they grow by appending; left zero).
add_library(tether_plugin_api INTERFACE)
add_library(Tether::plugin_api ALIAS tether_plugin_api)
set_target_properties(tether_plugin_api PROPERTIES EXPORT_NAME plugin_api)
target_include_directories(tether_plugin_api INTERFACE
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/runtime/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_options(tether_plugin_api INTERFACE
  $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang>:-Wno-missing-field-initializers>
  $<$<COMPILE_LANG_AND_ID:C,GNU,Clang>:-Wno-missing-field-initializers>)

include(cmake/TetherPlugin.cmake)
include(cmake/TetherSceneTests.cmake)

add_subdirectory(shapes)
add_subdirectory(runtime)
add_subdirectory(plugins)

install(DIRECTORY scripts/ DESTINATION ${TETHER_SCRIPT_DIR_REL})
install(DIRECTORY runtime/include/tether DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
include(cmake/TetherPackage.cmake)

if(TETHER_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TETHER_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
