# Fuzzes FUZZER for SECONDS on a fresh copy of the seed corpus CORPUS (which stays as it is), in
# WORK; a crashing input is left in WORK. OPTIONS: further libFuzzer flags (a CMake list).
# cmake -DFUZZER=... -DCORPUS=... -DWORK=... -DSECONDS=... [-DOPTIONS=...] -P run_fuzzer.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/corpus)
file(COPY ${CORPUS}/ DESTINATION ${WORK}/corpus)
execute_process(
  COMMAND ${FUZZER} ${OPTIONS} -max_total_time=${SECONDS} -print_final_stats=1
          -artifact_prefix=${WORK}/ ${WORK}/corpus
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${FUZZER} found a failing input (exit ${rc}): see ${WORK}")
endif()
