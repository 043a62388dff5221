# Tests that need a real SocketCAN interface. Each runs through tools/can-run.sh: natively where
# this host has (or can create) vcan0, else in tools/vcan-vm.sh's throwaway VM (TCG, so boot
# takes seconds), else it is reported as skipped (exit 77). Run them with `ctest -L hil`.

set(AUV_CAN_RUN ${PROJECT_SOURCE_DIR}/tools/can-run.sh)
# Default wall-clock budget per test, seconds: a TCG boot plus a slow, loaded CI machine.
set(AUV_HIL_DEFAULT_TIMEOUT_S 600)

# Shared properties of every hil test: CTest's limit sits 60 s above the script's own, so the
# script's clear "timed out" message and the guest's output come out before CTest kills it.
function(_auv_hil_properties name timeout_s labels)
  math(EXPR _ctest_timeout "${timeout_s} + 60")
  set_tests_properties(${name} PROPERTIES
    LABELS "hil;${labels}"
    SKIP_RETURN_CODE 77
    TIMEOUT ${_ctest_timeout})
endfunction()

# auv_add_can_test(NAME <name> COMMAND <cmd> [args...] [TIMEOUT <s>] [IFACES <if>...]
#                  [LABELS <label>...])
# Runs COMMAND (in the test's build directory) next to the vcan interfaces IFACES (default vcan0).
# COMMAND reads the first interface from $AUV_VM_IFACE and writes any results into $AUV_VM_OUT,
# which is ${CMAKE_CURRENT_BINARY_DIR}/<name>.out on the host, kept after the run; the rest of the
# file system is read-only in the VM. COMMAND's exit status is the test's; 77 means skipped.
function(auv_add_can_test)
  cmake_parse_arguments(T "" "NAME;TIMEOUT" "COMMAND;IFACES;LABELS" ${ARGN})
  if(NOT T_NAME OR NOT T_COMMAND)
    message(FATAL_ERROR "auv_add_can_test needs NAME and COMMAND")
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT ${AUV_HIL_DEFAULT_TIMEOUT_S})
  endif()
  set(_ifaces)
  foreach(_i ${T_IFACES})
    list(APPEND _ifaces --iface ${_i})
  endforeach()
  add_test(NAME ${T_NAME}
    COMMAND ${AUV_CAN_RUN} ${_ifaces} --timeout ${T_TIMEOUT}
            --out ${CMAKE_CURRENT_BINARY_DIR}/${T_NAME}.out -- ${T_COMMAND}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  _auv_hil_properties(${T_NAME} ${T_TIMEOUT} "${T_LABELS}")
endfunction()

# The harness itself: cansend/candump, python-can, SO_TIMESTAMP, error frames, CAN FD, and the
# guest's files read back on the host. It calls can-run.sh itself, then checks the results here.
add_test(NAME hil_vcan_smoke
  COMMAND ${PROJECT_SOURCE_DIR}/tools/vcan-smoke.sh --timeout ${AUV_HIL_DEFAULT_TIMEOUT_S}
          --out ${CMAKE_CURRENT_BINARY_DIR}/hil_vcan_smoke.out
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
_auv_hil_properties(hil_vcan_smoke ${AUV_HIL_DEFAULT_TIMEOUT_S} "smoke")

# auv_add_can_test itself: both requested interfaces exist in the run and are up vcans.
auv_add_can_test(NAME hil_vcan_ifaces_up
  COMMAND ${PROJECT_SOURCE_DIR}/tools/vcan-up.sh --check vcan0 vcan1
  IFACES vcan0 vcan1
  TIMEOUT 300)
