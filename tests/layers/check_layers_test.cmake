# Runs cmake/check_layers.cmake on a fixture tree (tests/data/layer-check/<FIXTURE>) and checks
# the verdict: with EXPECTED (a file of "file:line: error: ..." lines) it must fail and print
# exactly those errors, in that order; without, it must pass and touch its stamp.
#   cmake -DCHECKER=... -DFIXTURE=<dir> -DLAYERS=<table> [-DEXPECTED=<file>] -DWORK=<dir> -P check_layers_test.cmake
set(stamp "${WORK}/layer-check-${FIXTURE_NAME}.stamp")
file(REMOVE "${stamp}")
execute_process(
  COMMAND "${CMAKE_COMMAND}" "-DROOT=${FIXTURE}/engine" "-DSHOW_ROOT=${FIXTURE}" "-DLAYERS=${LAYERS}"
          "-DSTAMP=${stamp}" -P "${CHECKER}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(APPEND out "${err}")
string(REGEX MATCHALL "[^\n]*: error: [^\n]*" got "${out}")

if(DEFINED EXPECTED)
  file(STRINGS "${EXPECTED}" want)
  if(rc EQUAL 0)
    message(FATAL_ERROR "the checker passed a tree with bad includes:\n${out}")
  endif()
  if(EXISTS "${stamp}")
    message(FATAL_ERROR "the checker failed but still touched its stamp (the build would not re-run it)")
  endif()
  if(NOT got STREQUAL want)
    list(JOIN want "\n" want_text)
    list(JOIN got "\n" got_text)
    message(FATAL_ERROR "errors differ.\nwant:\n${want_text}\ngot:\n${got_text}")
  endif()
  list(LENGTH got n)
  message(STATUS "refused, as expected, with ${n} errors")
else()
  if(NOT rc EQUAL 0 OR got)
    message(FATAL_ERROR "the checker refused a well-layered tree:\n${out}")
  endif()
  if(NOT EXISTS "${stamp}")
    message(FATAL_ERROR "the checker passed but did not touch its stamp")
  endif()
  message(STATUS "passed, as expected")
endif()
