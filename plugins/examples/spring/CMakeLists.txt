# A Tether plugin built outside Tether's tree, against the installed package
# only: copy this folder to start your own.
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<tether prefix> && cmake --build build
#   ctest --test-dir build        # the scene tests, with the installed tether
cmake_minimum_required(VERSION 3.25)
project(tether_spring LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(Tether 0.1 REQUIRED)

# Builds build/lib/tether/plugins/spring.so and its manifest spring.kinds.
tether_add_plugin(spring KINDS spring SOURCES spring.cpp)
target_compile_options(spring PRIVATE -Wall -Wextra)

# Each tests/*_test.lua is one CTest test, run by the installed `tether`
# with build/lib/tether/plugins on TETHER_PLUGIN_PATH.
enable_testing()
tether_add_scene_tests(tests PREFIX spring)
