# Pictures: the renderer's promises checked on real images (EGL surfaceless
# on Mesa's llvmpipe, as in use), and the CLI's picture options end to end.
add_executable(render_tests camera_test.cpp snapshot_test.cpp film_strip_test.cpp plot_test.cpp png_test.cpp)
target_link_libraries(render_tests PRIVATE tether_runtime GTest::gtest_main)
target_compile_definitions(render_tests PRIVATE TETHER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(render_tests verlet stick pin box_world plane)
gtest_discover_tests(render_tests PROPERTIES LABELS render)

add_test(NAME cli_pictures
         COMMAND ${CMAKE_COMMAND} -DTETHER=$<TARGET_FILE:tether> -DSOURCE=${CMAKE_SOURCE_DIR}
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli_pictures -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_pictures.cmake)
