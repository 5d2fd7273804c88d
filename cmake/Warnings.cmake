# tonerdem_warnings: an interface target carrying the project's warning flags.
add_library(tonerdem_warnings INTERFACE)
target_compile_options(tonerdem_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align
  $<$<BOOL:${TONERDEM_WERROR}>:-Werror>)
