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
add_subdirectory(cli)
add_subdirectory(sdk)
