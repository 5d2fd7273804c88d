# libFuzzer targets for the input loaders (TONERDEM_FUZZ, Clang only). The loader sources and the
# toml++ parser (header-only here) are compiled with coverage instrumentation and address/undefined
# sanitizers. CTest replays each seed corpus (corpus/<target>/) and fuzzes each target briefly on a
# copy of it; docs/robustness.md describes the set-up.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "TONERDEM_FUZZ needs Clang (libFuzzer); see the `fuzz` preset")
endif()
set(TONERDEM_FUZZ_SECONDS 20 CACHE STRING "Length of each CTest fuzzing run [s]")

set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
add_library(tonerdem_fuzz_loaders STATIC
  ${CMAKE_SOURCE_DIR}/core/config_toml.cpp
  ${CMAKE_SOURCE_DIR}/core/field_map_io.cpp
  ${CMAKE_SOURCE_DIR}/core/io/hdf5_data.cpp
  ${CMAKE_SOURCE_DIR}/core/io/hdf5_file.cpp
  ${CMAKE_SOURCE_DIR}/core/io/hdf5_time_series.cpp
  ${CMAKE_SOURCE_DIR}/core/toml_shield.cpp
  ${CMAKE_SOURCE_DIR}/kernels/magnetic/field_map.cpp)
get_target_property(toml_include tomlplusplus::tomlplusplus INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(tonerdem_fuzz_loaders PUBLIC ${CMAKE_SOURCE_DIR})
target_include_directories(tonerdem_fuzz_loaders SYSTEM PUBLIC ${HDF5_C_INCLUDE_DIRS} ${toml_include})
target_compile_options(tonerdem_fuzz_loaders PUBLIC ${sanitizers} PRIVATE -fsanitize=fuzzer-no-link)
target_link_options(tonerdem_fuzz_loaders PUBLIC ${sanitizers})
target_link_libraries(tonerdem_fuzz_loaders PUBLIC ${HDF5_C_LIBRARIES} PRIVATE tonerdem_warnings)

foreach(name config field_map_csv field_map_hdf5)
  set(target fuzz_${name})
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  add_executable(${target} ${target}.cpp)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${target} PRIVATE tonerdem_fuzz_loaders tonerdem_warnings)
  set(options -timeout=10)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict)
    list(APPEND options -dict=${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict)
  endif()
  add_test(NAME ${target}.corpus COMMAND ${target} ${options} -runs=0 ${corpus})
  add_test(NAME ${target}.run
           COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:${target}> -DCORPUS=${corpus}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${name} -DSECONDS=${TONERDEM_FUZZ_SECONDS}
                   "-DOPTIONS=${options}" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
  set_tests_properties(${target}.run PROPERTIES TIMEOUT 90)
endforeach()
