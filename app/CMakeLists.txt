# The one command-line program, `purkinje`, with one file per subcommand.
file(GLOB app_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(purkinje ${app_srcs})
target_link_libraries(purkinje PRIVATE purkinje_eval purkinje_sim purkinje_core CLI11::CLI11)
