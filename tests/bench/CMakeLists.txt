add_test(NAME bench_quick_output
         COMMAND ${CMAKE_COMMAND} -DTETHER=$<TARGET_FILE:tether> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/bench-out
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/bench_quick_check.cmake)
