# Plugins that the catalog must refuse (and one it must accept), each in a
# directory of test plugins with its manifest.
set(test_plugin_dir ${CMAKE_CURRENT_BINARY_DIR}/test_plugins)
function(test_plugin name case kind manifest_kind)
  add_library(${name} MODULE test_plugins/test_plugins.cpp)
  set_target_properties(${name} PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${test_plugin_dir}
                        CXX_VISIBILITY_PRESET hidden)
  target_compile_definitions(${name} PRIVATE TEST_PLUGIN_CASE=${case} TEST_PLUGIN_KIND="${kind}")
  target_link_libraries(${name} PRIVATE Tether::plugin_api)
  file(GENERATE OUTPUT ${test_plugin_dir}/${name}.kinds CONTENT "${manifest_kind}\n")
endfunction()
test_plugin(good 0 good_kind good_kind)
test_plugin(wrong_abi 1 wrong_abi_kind wrong_abi_kind)
test_plugin(no_entry 2 no_entry_kind no_entry_kind)
test_plugin(twice 3 twice_kind twice_kind)
test_plugin(bad_schema 4 bad_schema_kind bad_schema_kind)
test_plugin(mismatch 0 registered_kind listed_kind)
file(WRITE ${test_plugin_dir}/not_a_library.so "this is text, not an ELF file\n")
file(WRITE ${test_plugin_dir}/not_a_library.kinds "not_a_library_kind\n")
file(WRITE ${test_plugin_dir}/missing.kinds "missing_kind\n")

add_executable(runtime_tests plugin_catalog_test.cpp constraint_batch_test.cpp colouring_test.cpp world_test.cpp
  watchdog_test.cpp)
target_link_libraries(runtime_tests PRIVATE tether_runtime GTest::gtest_main)
target_compile_definitions(runtime_tests PRIVATE
  TEST_PLUGIN_DIR="${test_plugin_dir}" BUILTIN_PLUGIN_DIR="${TETHER_PLUGIN_OUTPUT_DIR}")
add_dependencies(runtime_tests good wrong_abi no_entry twice bad_schema mismatch verlet stick)
gtest_discover_tests(runtime_tests)
