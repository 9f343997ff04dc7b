find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
include(GoogleTest)

add_subdirectory(shapes)
add_subdirectory(plugins)
add_subdirectory(runtime)
add_subdirectory(render)
add_subdirectory(benchmarks)
add_subdirectory(bench)

tether_add_scene_tests(${CMAKE_CURRENT_SOURCE_DIR}/scenes)
# Numerical stability under extreme scenes: bounded steps, figures printed.
tether_add_scene_tests(${CMAKE_CURRENT_SOURCE_DIR}/stress PREFIX stress LABELS stress)
add_subdirectory(cli)
add_subdirectory(sdk)
