# The soak run's pictures (bench/soak.sh): particle count and resident set against the step.
add_executable(tonerdem_soak_plot soak_plot.cpp)
target_link_libraries(tonerdem_soak_plot PRIVATE tonerdem_core tonerdem_warnings)
