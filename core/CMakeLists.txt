# State and orchestration: stores, boundaries, config, scenarios, the Simulation, I/O.
file(GLOB_RECURSE core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tonerdem_core STATIC ${core_sources})
target_include_directories(tonerdem_core PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(tonerdem_core
  PUBLIC tonerdem_kernels Eigen3::Eigen TBB::tbb tomlplusplus::tomlplusplus
         ${HDF5_C_LIBRARIES}
  PRIVATE nlohmann_json::nlohmann_json tonerdem_warnings)
target_link_libraries(tonerdem_core PUBLIC PNG::PNG)
target_include_directories(tonerdem_core SYSTEM PUBLIC ${HDF5_C_INCLUDE_DIRS})
