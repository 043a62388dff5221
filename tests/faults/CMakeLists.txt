# SPDX-License-Identifier: Apache-2.0
# Fault injection (docs/faults.md): the injector's unit suite, and the fault catalogue
# (sim_host/scenarios/faults/*.scn) run through auv-sim and checked against each case's expect.*
# keys, once per controller scalar; each case's log is replayed by auv-replay with the same faults. `ctest -L faults` runs them alone.
auv_add_cpputest(
  NAME test_faults
  SOURCES test_fault_injector.cpp
  LIBS auv_sim auv_core
  LABELS faults)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
foreach(_scalar double float fixed)
  add_test(NAME fault_catalogue_${_scalar}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_faults.py
            --auv-sim $<TARGET_FILE:auv-sim> --scalar ${_scalar}
            --work ${CMAKE_CURRENT_BINARY_DIR}/work-${_scalar}
            --auv-replay $<TARGET_FILE:auv-replay>
            --paper ${PROJECT_SOURCE_DIR}/sim_host/scenarios/paper-undisturbed.scn
            ${PROJECT_SOURCE_DIR}/sim_host/scenarios/faults)
  set_tests_properties(fault_catalogue_${_scalar} PROPERTIES LABELS "faults;closed_loop" TIMEOUT 300)
endforeach()

# The injector's own checks on the same catalogue (replay bit for bit, seeds, bad keys, no nan in
# the JSON) without the expectations, so they stay visible while the controller misses targets.
add_test(NAME fault_injection_checks
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_faults.py --no-fail
          --auv-sim $<TARGET_FILE:auv-sim> --scalar double
          --work ${CMAKE_CURRENT_BINARY_DIR}/work-checks
          --auv-replay $<TARGET_FILE:auv-replay>
          --paper ${PROJECT_SOURCE_DIR}/sim_host/scenarios/paper-undisturbed.scn
          ${PROJECT_SOURCE_DIR}/sim_host/scenarios/faults)
set_tests_properties(fault_injection_checks PROPERTIES LABELS "faults" TIMEOUT 300)

# Over SocketCAN (label hil: a vcan, natively or in tools/can-run.sh's VM, about 60 s): auv-plant
# injects the faults, auv-ctl is the controller; for faults that leave a fresh sample in every
# period (no failsafe: auv-ctl's lockstep clock ticks on frame arrival, so a failsafe's first and
# last period differ from auv-sim's by one zero set) the JSON line and the CSV equal auv-sim's.
if(TARGET auv-ctl AND TARGET auv-plant)
  set(_faults_dir ${PROJECT_SOURCE_DIR}/sim_host/scenarios/faults)
  add_test(NAME hil_faults_lockstep
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_faults_hil.py
            --src ${PROJECT_SOURCE_DIR} --build ${PROJECT_BINARY_DIR}
            --out ${CMAKE_CURRENT_BINARY_DIR}/hil_faults_lockstep.out --timeout 540
            ${_faults_dir}/replay-13.scn ${_faults_dir}/cmd-lost-set.scn)
  set_tests_properties(hil_faults_lockstep PROPERTIES LABELS "hil;faults" SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()
