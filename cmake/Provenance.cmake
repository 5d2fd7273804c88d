# Records version, git hash and build type in a generated header for the output files' provenance.
find_package(Git QUIET)
set(TONERDEM_GIT_HASH "unknown")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE _hash
    OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE _rc)
  if(_rc EQUAL 0)
    set(TONERDEM_GIT_HASH "${_hash}")
  endif()
endif()
configure_file(${CMAKE_CURRENT_LIST_DIR}/provenance.hpp.in
  ${CMAKE_BINARY_DIR}/generated/tonerdem/provenance.hpp @ONLY)
