find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
include(GoogleTest)

add_subdirectory(plugins)
add_subdirectory(benchmarks)
