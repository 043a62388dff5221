# SPDX-License-Identifier: Apache-2.0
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

# auv_add_can_test itself (both requested interfaces exist in the run and are up vcans), then
# our SocketCAN port on the real vcan0 (auv-can-selftest: send/receive through the port, filters,
# timestamps), in one VM boot.
if(TARGET auv-can-selftest)
  auv_add_can_test(NAME hil_socketcan_port
    COMMAND sh -c "${PROJECT_SOURCE_DIR}/tools/vcan-up.sh --check vcan0 vcan1 && $<TARGET_FILE:auv-can-selftest> --can vcan0"
    IFACES vcan0 vcan1
    TIMEOUT 300)
endif()

# --- The controller and the plant as separate programs over vcan (auv-ctl, auv-plant) -----------
# tests/hil/hil_test.sh runs the host side (auv-sim in-process, the comparisons, the replays) and
# one tools/can-run.sh invocation per test for the part beside the vcan (tools/hil-run.sh: candump,
# auv-ctl in the background, auv-plant). Results and the candump log of every case stay in
# <build>/tests/hil/<test>.out/hil/.
if(TARGET auv-ctl AND TARGET auv-plant AND TARGET auv-replay)
  set(_hil_test ${CMAKE_CURRENT_SOURCE_DIR}/hil_test.sh)
  set(_hil_scenarios ${PROJECT_SOURCE_DIR}/sim_host/scenarios/paper-undisturbed.scn
                     ${PROJECT_SOURCE_DIR}/sim_host/scenarios/paper-disturbed.scn)

  # The paper's two scenarios, both controllers, over vcan in lockstep: auv-sim's JSON lines and
  # CSVs bit for bit (one VM boot for the four cases; about 60 s under TCG).
  add_test(NAME hil_lockstep_paper
    COMMAND ${_hil_test} lockstep --build ${PROJECT_BINARY_DIR}
            --out ${CMAKE_CURRENT_BINARY_DIR}/hil_lockstep_paper.out --timeout 540 ${_hil_scenarios})
  _auv_hil_properties(hil_lockstep_paper 540 "lockstep")
  set_tests_properties(hil_lockstep_paper PROPERTIES FIXTURES_SETUP hil_lockstep_logs)

  # The candump logs of that run replayed offline into the controller: commands bit for bit.
  add_test(NAME hil_replay_lockstep_logs
    COMMAND ${_hil_test} replay-hil --build ${PROJECT_BINARY_DIR}
            --out ${CMAKE_CURRENT_BINARY_DIR}/hil_lockstep_paper.out ${_hil_scenarios})
  set_tests_properties(hil_replay_lockstep_logs PROPERTIES
    LABELS "hil" SKIP_RETURN_CODE 77 TIMEOUT 120 FIXTURES_REQUIRED hil_lockstep_logs)

  # Realtime at 20 Hz for 30 s: zero missed deadlines, latency reported. Alone on the machine:
  # another VM beside it would take the CPU it is measured on.
  add_test(NAME hil_realtime_20hz
    COMMAND ${_hil_test} realtime --build ${PROJECT_BINARY_DIR}
            --out ${CMAKE_CURRENT_BINARY_DIR}/hil_realtime_20hz.out --timeout 240 --rate-hz 20
            --duration 30 ${PROJECT_SOURCE_DIR}/sim_host/scenarios/paper-disturbed.scn)
  _auv_hil_properties(hil_realtime_20hz 240 "realtime")
  set_tests_properties(hil_realtime_20hz PROPERTIES RUN_SERIAL TRUE)

  # The DBC-driven python-can peer against auv-ctl (no code of ours on the plant side).
  auv_add_can_test(NAME hil_peer_plant
    COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/peer_plant.py
            --ctl $<TARGET_FILE:auv-ctl> --dbc ${PROJECT_SOURCE_DIR}/firmware/protocol/auv.dbc
            --scenario ${CMAKE_CURRENT_SOURCE_DIR}/peer-north.scn
            --mission ${CMAKE_CURRENT_SOURCE_DIR}/peer-north-mission.txt
    TIMEOUT 240 LABELS peer)

  # No vcan needed (label replay, runs everywhere): auv-sim --log records the frames crossing its
  # in-memory bus; every log replays bit for bit and the replay detects a changed command.
  add_test(NAME replay_inprocess_logs
    COMMAND ${_hil_test} replay-inproc --build ${PROJECT_BINARY_DIR}
            --out ${CMAKE_CURRENT_BINARY_DIR}/replay_inprocess_logs.out ${_hil_scenarios})
  set_tests_properties(replay_inprocess_logs PROPERTIES LABELS "replay" TIMEOUT 120)
endif()

# A python-can supervisor written from the DBC alone uploads a mission (refused arming before it),
# arms, sees thrust, disarms and stops the controller over vcan (tools/auv-supervise;
# docs/supervision.md, docs/missions.md "Uploading with auv-supervise"). Not in the default set yet: on a loaded host
# about one run in four sees no thrust while armed (CtrlStatus Init or Failsafe), cause not found
# yet; run it with `ctest -C supervise -R hil_supervise`.
if(TARGET auv-ctl AND TARGET auv-plant)
  add_test(NAME hil_supervise
    COMMAND ${AUV_CAN_RUN} --timeout 300 --out ${CMAKE_CURRENT_BINARY_DIR}/hil_supervise.out --
            ${CMAKE_CURRENT_SOURCE_DIR}/hil_supervise.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
    CONFIGURATIONS supervise
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  _auv_hil_properties(hil_supervise 300 "supervise")
endif()
