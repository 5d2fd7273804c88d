# TONERDEM_SANITIZE: "" (none), "address,undefined" or "thread". Applied to every target.
set(TONERDEM_SANITIZE "" CACHE STRING "Sanitizers to build with (address,undefined | thread)")
if(TONERDEM_SANITIZE)
  add_compile_options(-fsanitize=${TONERDEM_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${TONERDEM_SANITIZE})
  # GCC 12's -Wmaybe-uninitialized reports false positives inside libstdc++ (std::regex,
  # std::function) once the sanitizers' instrumentation is in; it stays on in the other builds.
  add_compile_options(-Wno-maybe-uninitialized)
endif()
