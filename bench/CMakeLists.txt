# Google Benchmark micro-benchmarks of the kernels (end-to-end runs: `tonerdem bench`).
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(tonerdem_bench_micro ${bench_sources})
target_link_libraries(tonerdem_bench_micro PRIVATE tonerdem_core benchmark::benchmark tonerdem_warnings)
add_subdirectory(soak_plot)
