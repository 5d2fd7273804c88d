# TONERDEM_SANITIZE: "" (none), "address,undefined" or "thread". Applied to every target.
set(TONERDEM_SANITIZE "" CACHE STRING "Sanitizers to build with (address,undefined | thread)")
if(TONERDEM_SANITIZE)
  add_compile_options(-fsanitize=${TONERDEM_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${TONERDEM_SANITIZE})
endif()
