# The one command-line program, `purkinje`, with one file per subcommand.
file(GLOB app_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(purkinje ${app_srcs})
target_link_libraries(purkinje PRIVATE purkinje_eval purkinje_sim purkinje_core CLI11::CLI11)

# End to end: `purkinje track` on a small rendered directory (tests/cli/track_cli_test.cmake).
if(PURKINJE_BUILD_TESTS)
  add_test(NAME purkinje_track_cli
           COMMAND ${CMAKE_COMMAND} -DPURKINJE=$<TARGET_FILE:purkinje>
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/track_cli_test
                   -P ${CMAKE_SOURCE_DIR}/tests/cli/track_cli_test.cmake
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(purkinje_track_cli PROPERTIES LABELS "regression" TIMEOUT 300)
endif()
