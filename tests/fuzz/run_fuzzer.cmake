# One bounded fuzz test, run by CTest as `cmake -D... -P run_fuzzer.cmake`:
#   1. replays every file in REGRESSIONS (inputs that once crashed: they must not any more);
#   2. fuzzes for SECONDS seconds from a scratch copy of CORPUS (the repository is not
#      written), or, when SECONDS is 0 or inputs in OPEN_FINDINGS still crash, only replays
#      the corpus.
# Variables: FUZZER, NAME, CORPUS, REGRESSIONS, OPEN_FINDINGS, SCRATCH, SECONDS, MAX_LEN, DICT.
cmake_minimum_required(VERSION 3.25)

foreach(variable FUZZER NAME CORPUS SCRATCH SECONDS MAX_LEN)
  if(NOT DEFINED ${variable})
    message(FATAL_ERROR "run_fuzzer.cmake: ${variable} is not set")
  endif()
endforeach()

file(REMOVE_RECURSE "${SCRATCH}")
file(MAKE_DIRECTORY "${SCRATCH}/corpus" "${SCRATCH}/artifacts")
set(options -timeout=10 -rss_limit_mb=2048 -max_len=${MAX_LEN} -print_final_stats=1
            -artifact_prefix=${SCRATCH}/artifacts/)
if(DICT AND EXISTS "${DICT}")
  list(APPEND options -dict=${DICT})
endif()

function(fail what)
  file(GLOB artifacts "${SCRATCH}/artifacts/*")
  string(REPLACE ";" "\n  " artifacts "${artifacts}")
  message(FATAL_ERROR "fuzz.${NAME}: ${what}\n"
          "Input that failed (libFuzzer's report is above):\n  ${artifacts}\n"
          "Reproduce: ${FUZZER} <that file>\n"
          "Once fixed, add it to tests/fuzz/regressions/${NAME}/ so every run replays it.")
endfunction()

# Inputs that once crashed: each is run once, any failure fails the test.
file(GLOB regressions LIST_DIRECTORIES false "${REGRESSIONS}/*")
list(FILTER regressions EXCLUDE REGEX "/README[^/]*$")
list(LENGTH regressions regression_count)
if(regression_count GREATER 0)
  message(STATUS "fuzz.${NAME}: replaying ${regression_count} regression inputs")
  execute_process(COMMAND "${FUZZER}" ${options} ${regressions}
                  WORKING_DIRECTORY "${SCRATCH}" RESULT_VARIABLE result)
  if(NOT result EQUAL 0)
    fail("a regression input fails again (exit ${result})")
  endif()
endif()

# Inputs of bugs not fixed yet: while one still crashes, fuzzing would only find it again.
file(GLOB open_findings LIST_DIRECTORIES false "${OPEN_FINDINGS}/*")
list(FILTER open_findings EXCLUDE REGEX "/README[^/]*$")
set(still_open "")
foreach(finding IN LISTS open_findings)
  execute_process(COMMAND "${FUZZER}" ${options} "${finding}" WORKING_DIRECTORY "${SCRATCH}"
                  RESULT_VARIABLE result OUTPUT_QUIET ERROR_QUIET)
  if(result EQUAL 0)
    message(STATUS "fuzz.${NAME}: open finding ${finding} no longer fails: move it to "
                   "tests/fuzz/regressions/${NAME}/")
  else()
    list(APPEND still_open "${finding}")
  endif()
endforeach()

file(GLOB seeds LIST_DIRECTORIES false "${CORPUS}/*")
if(seeds)
  file(COPY ${seeds} DESTINATION "${SCRATCH}/corpus")
endif()
if(still_open)
  string(REPLACE ";" "\n  " still_open "${still_open}")
  message(WARNING "fuzz.${NAME}: NOT FUZZING, only replaying the corpus: these open findings "
                  "still crash (see tests/fuzz/open_findings/README.md):\n  ${still_open}")
  set(mode -runs=0)
elseif(SECONDS GREATER 0)
  message(STATUS "fuzz.${NAME}: fuzzing for ${SECONDS} s from the seed corpus")
  set(mode -max_total_time=${SECONDS})
else()
  message(STATUS "fuzz.${NAME}: replaying the seed corpus")
  set(mode -runs=0)
endif()
execute_process(COMMAND "${FUZZER}" ${options} ${mode} "${SCRATCH}/corpus"
                WORKING_DIRECTORY "${SCRATCH}" RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  fail("the fuzzer found an input that crashes, hangs or breaks a property (exit ${result})")
endif()
