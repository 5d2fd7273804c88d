# The tonerdem command line: one file per subcommand, thin over core.
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(tonerdem ${app_sources})
target_link_libraries(tonerdem
  PRIVATE tonerdem_core CLI11::CLI11 nlohmann_json::nlohmann_json tonerdem_warnings)
# With MPI: `mpirun tonerdem ensemble` shares the members over the ranks (apps/mpi/).
if(MPI_CXX_FOUND)
  target_sources(tonerdem PRIVATE mpi/mpi_process_group.cpp)
  target_link_libraries(tonerdem PRIVATE MPI::MPI_CXX)
  target_compile_definitions(tonerdem PRIVATE TONERDEM_MPI)
endif()
