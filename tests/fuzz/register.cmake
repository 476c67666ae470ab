# Included from tests/CMakeLists.txt: builds the libFuzzer targets with clang++ (a project of
# their own, tests/fuzz/CMakeLists.txt, driven by ExternalProject) and registers one bounded
# fuzz run per target as a CTest test, fuzz.<target> (run_fuzzer.cmake).
set(COCOTTE_FUZZ_SECONDS 30 CACHE STRING
    "Seconds each fuzz.* test fuzzes; 0 only replays the corpus and the regression inputs")

find_program(COCOTTE_FUZZ_CXX NAMES clang++ clang++-14 DOC "clang++ with libFuzzer")
set(fuzz_ready FALSE)
if(COCOTTE_SANITIZE)
  # The fuzzers are built with ASan and UBSan anyway: running them again here adds nothing.
  message(STATUS "fuzz tests not registered in a COCOTTE_SANITIZE build: `make test` runs "
                 "them, under ASan and UBSan already")
elseif(COCOTTE_FUZZ_CXX)
  # clang without libclang-rt-14-dev has no libFuzzer: link a trivial target to find out.
  set(probe_dir "${CMAKE_CURRENT_BINARY_DIR}/fuzz-probe")
  file(WRITE "${probe_dir}/probe.cpp"
       "#include <cstddef>\n#include <cstdint>\n"
       "extern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }\n")
  execute_process(COMMAND "${COCOTTE_FUZZ_CXX}" -fsanitize=fuzzer,address,undefined probe.cpp
                          -o probe
                  WORKING_DIRECTORY "${probe_dir}" RESULT_VARIABLE probe_result
                  OUTPUT_QUIET ERROR_VARIABLE probe_error)
  if(probe_result EQUAL 0)
    set(fuzz_ready TRUE)
  else()
    message(WARNING "fuzz tests NOT registered: ${COCOTTE_FUZZ_CXX} cannot link a libFuzzer "
                    "target (install libclang-rt-14-dev; .ci/deps.sh does):\n${probe_error}")
  endif()
else()
  message(WARNING "fuzz tests NOT registered: no clang++ found (install clang and "
                  "libclang-rt-14-dev; .ci/deps.sh does)")
endif()

if(fuzz_ready)
  include(ExternalProject)
  set(fuzz_dir "${CMAKE_CURRENT_LIST_DIR}")
  set(fuzz_build "${CMAKE_CURRENT_BINARY_DIR}/fuzz")
  set(fuzz_targets csv structure dataset model trace runs manifest settings script)
  set(fuzz_binaries "")
  foreach(target IN LISTS fuzz_targets)
    list(APPEND fuzz_binaries "${fuzz_build}/fuzz_${target}")
  endforeach()
  # Always built: the sub-build decides what is out of date, as for any target.
  ExternalProject_Add(cocotte_fuzzers
    SOURCE_DIR "${fuzz_dir}"
    BINARY_DIR "${fuzz_build}"
    CMAKE_ARGS "-DCMAKE_CXX_COMPILER=${COCOTTE_FUZZ_CXX}" -DCMAKE_BUILD_TYPE=RelWithDebInfo
    INSTALL_COMMAND ""
    BUILD_ALWAYS ON
    BUILD_BYPRODUCTS ${fuzz_binaries})

  # The text readers stay small; model and trace files run to 10 KB.
  set(max_len_csv 4096)
  set(max_len_structure 4096)
  set(max_len_dataset 4096)
  set(max_len_model 16384)
  set(max_len_trace 16384)
  set(max_len_runs 4096)
  set(max_len_manifest 4096)
  set(max_len_settings 4096)
  set(max_len_script 4096)
  foreach(target IN LISTS fuzz_targets)
    add_test(NAME fuzz.${target}
             COMMAND "${CMAKE_COMMAND}"
                     "-DFUZZER=${fuzz_build}/fuzz_${target}"
                     "-DNAME=${target}"
                     "-DCORPUS=${fuzz_dir}/corpus/${target}"
                     "-DREGRESSIONS=${fuzz_dir}/regressions/${target}"
                     "-DOPEN_FINDINGS=${fuzz_dir}/open_findings/${target}"
                     "-DDICT=${fuzz_dir}/dict/${target}.dict"
                     "-DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/fuzz-scratch/${target}"
                     "-DSECONDS=${COCOTTE_FUZZ_SECONDS}"
                     "-DMAX_LEN=${max_len_${target}}"
                     -P "${fuzz_dir}/run_fuzzer.cmake")
    # Started first (high cost), so the other tests run beside them.
    math(EXPR fuzz_timeout "${COCOTTE_FUZZ_SECONDS} * 2 + 300")
    set_tests_properties(fuzz.${target} PROPERTIES LABELS fuzz COST 1000
                         TIMEOUT ${fuzz_timeout})
  endforeach()
  message(STATUS "fuzz tests registered: fuzz.{csv,structure,dataset,model,trace,runs,manifest,settings,script}, "
                 "${COCOTTE_FUZZ_SECONDS} s each (COCOTTE_FUZZ_SECONDS)")
endif()
