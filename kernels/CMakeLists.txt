# Stateless data-parallel physics over views. Depends on nothing else of the project.
file(GLOB_RECURSE kernel_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tonerdem_kernels STATIC ${kernel_sources})
target_include_directories(tonerdem_kernels PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(tonerdem_kernels PUBLIC OpenMP::OpenMP_CXX PRIVATE tonerdem_warnings)
# sqrt without the errno branch, so that loops of square roots vectorise (the results are the same:
# no argument is negative).
target_compile_options(tonerdem_kernels PRIVATE -fno-math-errno)
# No FMA contraction: the ISA versions of a loop (AVX-512 beside the x86-64 baseline, which has no
# FMA) must round every product and sum alike, so that their results are the same bits.
target_compile_options(tonerdem_kernels PRIVATE -ffp-contract=off)
