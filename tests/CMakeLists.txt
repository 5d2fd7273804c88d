# Catch2 (v2) suite: unit/, validation/ (against analytic results), cli/ (the command-line contract).
file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER test_sources EXCLUDE REGEX "/tests/fuzz/")  # libFuzzer targets: TONERDEM_FUZZ
add_executable(tonerdem_tests ${test_sources})
target_link_libraries(tonerdem_tests
  PRIVATE tonerdem_core Catch2::Catch2 nlohmann_json::nlohmann_json tonerdem_warnings)
target_include_directories(tonerdem_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(tonerdem_tests PRIVATE
  TONERDEM_CLI="$<TARGET_FILE:tonerdem>" TONERDEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(tonerdem_tests tonerdem)
if(MPI_CXX_FOUND)  # enables tests/cli/test_ensemble_mpi.cpp
  target_compile_definitions(tonerdem_tests PRIVATE TONERDEM_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
include(Catch)
catch_discover_tests(tonerdem_tests)
