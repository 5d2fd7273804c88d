# TONERDEM_SANITIZE: "" (none), "address,undefined" or "thread". Applied to every target.
set(TONERDEM_SANITIZE "" CACHE STRING "Sanitizers to build with (address,undefined | thread)")
if(TONERDEM_SANITIZE STREQUAL "thread")
  # ThreadSanitizer needs an OpenMP runtime it can see into: LLVM's libomp with the Archer tool
  # (libomp-14-dev), so Clang; GCC's libgomp is not instrumented and gives false reports. oneTBB's
  # headers are left uninstrumented like its library (cmake/tsan-ignorelist.txt, core/tsan.hpp).
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TONERDEM_SANITIZE=thread needs Clang (cmake --preset tsan)")
  endif()
  add_compile_options(-fsanitize-ignorelist=${CMAKE_CURRENT_LIST_DIR}/tsan-ignorelist.txt)
endif()
if(TONERDEM_SANITIZE)
  add_compile_options(-fsanitize=${TONERDEM_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${TONERDEM_SANITIZE})
  # GCC 12's -Wmaybe-uninitialized reports false positives inside libstdc++ (std::regex,
  # std::function) once the sanitizers' instrumentation is in; it stays on in the other builds.
  # (Clang, used by the tsan preset, has no such warning and refuses the unknown option.)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()
