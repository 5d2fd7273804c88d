# The tonerdem command line: one file per subcommand, thin over core.
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(tonerdem ${app_sources})
target_link_libraries(tonerdem PRIVATE tonerdem_core CLI11::CLI11 tonerdem_warnings)
