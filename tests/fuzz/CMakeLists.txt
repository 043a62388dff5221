# SPDX-License-Identifier: Apache-2.0
# Fuzzing and sanitizers (docs/fuzzing.md). This folder has three roles, by tree:
#   - the `fuzz` preset's tree (AUV_FUZZ=ON, clang-19, -fsanitize=fuzzer-no-link,address,undefined
#     everywhere): the libFuzzer targets;
#   - the `asan` preset's tree (AUV_SANITIZE=ON): nothing here, it runs the unit suites only;
#   - the host tree: the seed corpus generator and the CTest cases, label `fuzz` (the fixture
#     builds the fuzz tree, then each target runs a bounded number of inputs on the checked-in
#     corpus) and label `sanitize` (the fixture builds the asan tree, then its unit suites run).
set(AUV_FUZZ_TARGETS fuzz_control_task fuzz_decoders fuzz_scenario)

if(AUV_FUZZ)
  foreach(_t ${AUV_FUZZ_TARGETS})
    add_executable(${_t} ${_t}.cpp)
    target_link_options(${_t} PRIVATE -fsanitize=fuzzer)
    # The contract hook aborts: libFuzzer reports an assertion as a crash with its reproducer.
    target_link_libraries(${_t} PRIVATE auv_assert_abort)
    auv_host_flags(${_t})
  endforeach()
  target_link_libraries(fuzz_control_task PRIVATE auv_app auv_hal_memory)
  target_link_libraries(fuzz_decoders PRIVATE auv_core)
  target_link_libraries(fuzz_scenario PRIVATE auv_sim)
  return()
endif()
if(AUV_SANITIZE)
  return()
endif()

# The seed corpus generator; `fuzz_corpus` rewrites the checked-in corpus/ and regressions/
# from the encoders and the shipped scenario files.
set(AUV_FUZZ_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
add_executable(auv-fuzz-corpus make_corpus.cpp)
target_link_libraries(auv-fuzz-corpus PRIVATE auv_core)
auv_host_flags(auv-fuzz-corpus)
file(GLOB _auv_shipped_scenarios ${PROJECT_SOURCE_DIR}/sim_host/scenarios/*.scn)
add_custom_target(fuzz_corpus
  COMMAND auv-fuzz-corpus ${CMAKE_CURRENT_SOURCE_DIR} ${_auv_shipped_scenarios}
  COMMENT "Writing the fuzz seed corpus into ${AUV_FUZZ_CORPUS}")
# The generator itself works (into the build tree; the checked-in copy is not compared, so that
# a protocol change does not fail CI before the corpus is regenerated).
add_test(NAME fuzz.corpus_generator
  COMMAND auv-fuzz-corpus corpus_check ${_auv_shipped_scenarios}
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(fuzz.corpus_generator PROPERTIES LABELS fuzz)

# --- label `fuzz`: libFuzzer targets, built by clang-19 in build/fuzz -----------------------
# Bounded runs for CI: each target stops after AUV_FUZZ_RUNS inputs or AUV_FUZZ_MAX_S seconds,
# whichever comes first. A long campaign: docs/fuzzing.md.
set(AUV_FUZZ_RUNS 20000 CACHE STRING "inputs per fuzz target in the fuzz CTest label")
set(AUV_FUZZ_MAX_S 60 CACHE STRING "time cap per fuzz target in the fuzz CTest label, s")
# The toolchain probe: clang++-19 must compile and link a fuzzer with ASan and UBSan (clang-19,
# libclang-rt-19-dev, libfuzzer-19-dev; tools/setup.sh --all).
find_program(AUV_CLANGXX_19 clang++-19)
set(_auv_fuzz_ok FALSE)
if(AUV_CLANGXX_19)
  set(_probe ${CMAKE_CURRENT_BINARY_DIR}/fuzz_probe)
  file(WRITE ${_probe}.cpp
    "#include <cstddef>\n#include <cstdint>\n"
    "extern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }\n")
  execute_process(COMMAND ${AUV_CLANGXX_19} -fsanitize=fuzzer,address,undefined ${_probe}.cpp -o ${_probe}
    RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_QUIET)
  if(_rc EQUAL 0)
    set(_auv_fuzz_ok TRUE)
  endif()
endif()
if(NOT _auv_fuzz_ok)
  add_test(NAME fuzz.toolchain
    COMMAND sh -c "echo 'skipped: clang++-19 cannot link -fsanitize=fuzzer,address,undefined (tools/setup.sh --all installs clang-19, libclang-rt-19-dev, libfuzzer-19-dev)'; exit 77")
  set_tests_properties(fuzz.toolchain PROPERTIES SKIP_RETURN_CODE 77 LABELS fuzz)
else()
  add_test(NAME fuzz.build
    COMMAND ${CMAKE_COMMAND} -DPRESET=fuzz -DSRC=${PROJECT_SOURCE_DIR}
            -P ${PROJECT_SOURCE_DIR}/tests/target/build_preset.cmake
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(fuzz.build PROPERTIES FIXTURES_SETUP fuzz_tree LABELS fuzz TIMEOUT 1200)
  set(_auv_fuzz_bin ${PROJECT_SOURCE_DIR}/build/fuzz/tests/fuzz)
  foreach(_t ${AUV_FUZZ_TARGETS})
    string(REPLACE "fuzz_" "" _c ${_t})
    add_test(NAME fuzz.${_c}
      COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh ${_auv_fuzz_bin}/${_t} ${AUV_FUZZ_CORPUS}/${_c}
              ${CMAKE_CURRENT_BINARY_DIR}/run_${_c} -runs=${AUV_FUZZ_RUNS} -max_total_time=${AUV_FUZZ_MAX_S})
    set_tests_properties(fuzz.${_c} PROPERTIES FIXTURES_REQUIRED fuzz_tree LABELS fuzz TIMEOUT 600)
  endforeach()
  # Past findings, each input run once (docs/fuzzing.md "Findings").
  add_test(NAME fuzz.control_task_regressions
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh ${_auv_fuzz_bin}/fuzz_control_task
            ${CMAKE_CURRENT_SOURCE_DIR}/regressions/control_task ${CMAKE_CURRENT_BINARY_DIR}/run_regressions -runs=0)
  set_tests_properties(fuzz.control_task_regressions PROPERTIES FIXTURES_REQUIRED fuzz_tree LABELS fuzz TIMEOUT 300)
  add_test(NAME fuzz.decoders_regressions
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh ${_auv_fuzz_bin}/fuzz_decoders
            ${CMAKE_CURRENT_SOURCE_DIR}/regressions/decoders ${CMAKE_CURRENT_BINARY_DIR}/run_regressions_decoders -runs=0)
  set_tests_properties(fuzz.decoders_regressions PROPERTIES FIXTURES_REQUIRED fuzz_tree LABELS fuzz TIMEOUT 300)
endif()

# --- label `sanitize`: every unit suite under ASan + UBSan, in build/asan --------------------
add_test(NAME sanitize.build_asan
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/build_asan.cmake
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(sanitize.build_asan PROPERTIES FIXTURES_SETUP asan_tree LABELS sanitize TIMEOUT 2400)
add_test(NAME sanitize.unit_suites
  COMMAND ${CMAKE_CTEST_COMMAND} --preset asan
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(sanitize.unit_suites PROPERTIES FIXTURES_REQUIRED asan_tree LABELS sanitize TIMEOUT 2400)
