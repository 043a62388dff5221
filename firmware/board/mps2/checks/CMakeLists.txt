# SPDX-License-Identifier: Apache-2.0
# Board checks, registered with the CTest of the cross build:
#   ctest --test-dir build/m4f          (or build/m3)
# They prove the claims of the port: exit codes reach the host, faults are reported, and the
# no-heap / no-double rules really reject an image. The three violation images are excluded
# from `all`; only their tests build them, and the tests pass when the build fails the right way.
enable_testing()

set(_run ${PROJECT_SOURCE_DIR}/tools/run-qemu.sh)
string(REGEX REPLACE "^mps2-" "" _qboard "${AUV_BOARD}")

firmware_target_image(auv-check-exit42 SOURCES exit_code.cpp)
firmware_target_image(auv-check-fault SOURCES fault.cpp)
firmware_target_image(auv-check-heap-malloc SOURCES heap_malloc.cpp)
firmware_target_image(auv-check-heap-new SOURCES heap_new.cpp)
firmware_target_image(auv-check-double SOURCES double_use.cpp)
set_target_properties(auv-check-heap-malloc auv-check-heap-new auv-check-double
  PROPERTIES EXCLUDE_FROM_ALL TRUE)

add_test(NAME mps2.hello_exits_zero
  COMMAND ${_run} --board ${_qboard} $<TARGET_FILE:auv-hello> --timeout 30)
set_tests_properties(mps2.hello_exits_zero PROPERTIES
  PASS_REGULAR_EXPRESSION "auv-hello: OK" FAIL_REGULAR_EXPRESSION "FAULT|failed|MISMATCH")

add_test(NAME mps2.exit_code_reaches_host
  COMMAND ${_run} --board ${_qboard} $<TARGET_FILE:auv-check-exit42> --timeout 30 --expect-exit 42)

add_test(NAME mps2.hardfault_reports_and_exits_nonzero
  COMMAND ${_run} --board ${_qboard} $<TARGET_FILE:auv-check-fault> --timeout 30 --expect-exit 4)
set_tests_properties(mps2.hardfault_reports_and_exits_nonzero PROPERTIES
  FAIL_REGULAR_EXPRESSION "still running")

add_test(NAME mps2.link_rejects_malloc
  COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target auv-check-heap-malloc)
set_tests_properties(mps2.link_rejects_malloc PROPERTIES
  PASS_REGULAR_EXPRESSION "undefined reference to `__wrap_malloc'")

add_test(NAME mps2.link_rejects_operator_new
  COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target auv-check-heap-new)
set_tests_properties(mps2.link_rejects_operator_new PROPERTIES
  PASS_REGULAR_EXPRESSION "undefined reference to `__wrap__Znwj'")

add_test(NAME mps2.check_image_rejects_double
  COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target auv-check-double)
set_tests_properties(mps2.check_image_rejects_double PROPERTIES
  PASS_REGULAR_EXPRESSION "auv-check-double.elf: uses double arithmetic")

# The three build checks share the build tree with each other.
set_tests_properties(mps2.link_rejects_malloc mps2.link_rejects_operator_new
  mps2.check_image_rejects_double PROPERTIES RESOURCE_LOCK auv_build_tree)

add_test(NAME mps2.insn_count_is_deterministic_and_linear
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/insn_count_check.sh ${_run} ${_qboard}
          $<TARGET_FILE:auv-hello> ${CMAKE_CURRENT_BINARY_DIR}/insn_count)
set_tests_properties(mps2.insn_count_is_deterministic_and_linear PROPERTIES
  PASS_REGULAR_EXPRESSION "PASS: deterministic and linear")
