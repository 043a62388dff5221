# SPDX-License-Identifier: Apache-2.0
# Protocol codec, E2E and assembler unit tests, and the DBC agreement test (dbc_check).
auv_add_cpputest(NAME test_protocol
  SOURCES test_e2e.cpp test_protocol.cpp
  LABELS protocol)

# Host program that prints frames encoded by our codec and decodes frames given to it; the
# python script compares both directions with the DBC parsed by canmatrix.
add_executable(auv-dbc-vectors dbc_vectors.cpp)
target_link_libraries(auv-dbc-vectors PRIVATE auv_core)
auv_host_flags(auv-dbc-vectors)

# Debian's python3-canmatrix lives in /usr/lib/python3/dist-packages: prefer the system python
# over a pyenv or venv one that cannot see it.
find_program(AUV_SYSTEM_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT AUV_SYSTEM_PYTHON3)
  find_program(AUV_SYSTEM_PYTHON3 NAMES python3 REQUIRED)
endif()
set(_auv_dbc ${PROJECT_SOURCE_DIR}/firmware/protocol/auv.dbc)
if(NOT EXISTS ${_auv_dbc})
  set(_auv_dbc ${CMAKE_CURRENT_LIST_DIR}/../../firmware/protocol/auv.dbc)
endif()
add_test(NAME dbc_check
  COMMAND ${AUV_SYSTEM_PYTHON3} ${CMAKE_CURRENT_LIST_DIR}/../../tools/dbc_check.py
          --dbc ${_auv_dbc} --vectors $<TARGET_FILE:auv-dbc-vectors>)
# 77: canmatrix missing, reported with the reason; any other non-zero exit is a failure.
set_tests_properties(dbc_check PROPERTIES LABELS "unit;protocol" SKIP_RETURN_CODE 77)
# tools/auv-log decodes every message of the DBC (mission, parameters, telemetry included) from a
# log of our encoders' frames, in physical units, and draws the telemetry figure.
add_test(NAME auv_log_messages
  COMMAND ${AUV_SYSTEM_PYTHON3} ${CMAKE_CURRENT_LIST_DIR}/check_auv_log_messages.py
          ${CMAKE_CURRENT_LIST_DIR}/../../tools/auv-log $<TARGET_FILE:auv-dbc-vectors> ${_auv_dbc}
          ${CMAKE_CURRENT_BINARY_DIR}/auv_log_messages)
set_tests_properties(auv_log_messages PROPERTIES LABELS "unit;protocol;cli" SKIP_RETURN_CODE 77 TIMEOUT 120)
# tools/auv-supervise's mission upload against our MissionReceiver (the frames, the record
# fields, CRC-32, the controller's verdict; Resend and Rejected over python-can's virtual bus;
# bad mission files). The vcan flight with auv-ctl is hil_supervise (tests/hil, -C supervise).
add_test(NAME supervise_mission
  COMMAND ${AUV_SYSTEM_PYTHON3} ${CMAKE_CURRENT_LIST_DIR}/check_supervise_mission.py
          ${CMAKE_CURRENT_LIST_DIR}/../../tools/auv-supervise $<TARGET_FILE:auv-dbc-vectors> ${_auv_dbc}
          ${CMAKE_CURRENT_LIST_DIR}/mission-three-segments.txt ${CMAKE_CURRENT_BINARY_DIR}/supervise_mission)
set_tests_properties(supervise_mission PROPERTIES LABELS "unit;protocol;cli" SKIP_RETURN_CODE 77 TIMEOUT 120)
add_test(NAME busload
  COMMAND ${AUV_SYSTEM_PYTHON3} ${CMAKE_CURRENT_LIST_DIR}/../../tools/busload.py --dbc ${_auv_dbc}
          --check-max-load 0.5)
set_tests_properties(busload PROPERTIES LABELS "unit;protocol")

# Gap-closing suite of the mutation campaign (docs/mutation.md): the receivers and encoders at
# every edge of their documented contract.
auv_add_cpputest(NAME test_protocol_bounds
  SOURCES test_assembler_bounds.cpp
  LABELS protocol)

# The telemetry codec (core/include/auv/core/telemetry.hpp): layout, reserved values, receiver.
auv_add_cpputest(NAME test_telemetry
  SOURCES test_telemetry.cpp
  LABELS protocol)

# Mission transfer (core/include/auv/core/mission_transfer.hpp): records, CRC-32, whole
# transfers with loss, reordering, duplicates, corruption and timeouts, acks, start command.
auv_add_cpputest(NAME test_mission_transfer
  SOURCES test_mission_transfer.cpp
  LABELS protocol fixed)
