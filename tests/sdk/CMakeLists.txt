# Tether as its users get it: installed into a prefix, a plugin built against
# that prefix alone, and the Lua module in the stock lua5.4 interpreter.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_program(LUA_INTERPRETER lua5.4 REQUIRED)

set(environment
  TETHER_EXE=$<TARGET_FILE:tether>
  TETHER_LUA_MODULE=$<TARGET_FILE:tether_lua>
  TETHER_TEST_PLUGIN_DIR=$<TARGET_FILE_DIR:good>
  LUA_INTERPRETER=${LUA_INTERPRETER}
  TETHER_PLUGIN_PATH=)

# Installs this build into a fresh prefix and builds plugins/examples/spring
# against it: configuring, compiling and its scene tests take ~15 s.
add_test(NAME sdk/install_round_trip
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/install_round_trip.py
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(sdk/install_round_trip PROPERTIES TIMEOUT 600 ENVIRONMENT
  "${environment};CMAKE_COMMAND=${CMAKE_COMMAND};CTEST_COMMAND=${CMAKE_CTEST_COMMAND};TETHER_BUILD_DIR=${CMAKE_BINARY_DIR};TETHER_WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/round_trip")

add_test(NAME sdk/lua_module COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/lua_module_test.py
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(sdk/lua_module PROPERTIES ENVIRONMENT "${environment}")

add_test(NAME sdk/api_docs COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/api_docs_test.py
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(sdk/api_docs PROPERTIES ENVIRONMENT "${environment}")
