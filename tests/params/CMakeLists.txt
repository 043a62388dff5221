# SPDX-License-Identifier: Apache-2.0
# Parameters over the bus: the ParamReq / ParamAck codec and the binary32 wire value
# (core/include/auv/core/param_protocol.hpp), the parameter table and the server
# (firmware/app/include/auv/app/parameters.hpp, param_server.hpp) in every scalar.
auv_add_cpputest(NAME test_param_protocol
  SOURCES test_param_protocol.cpp
  LABELS protocol params)

auv_add_cpputest(NAME test_param_server
  SOURCES test_param_server.cpp
  LIBS auv_app
  LABELS app params)

# auv-param over the in-process bus: list, get, set, every refusal and bad input.
if(TARGET auv-param)
  add_test(NAME auv_param_cli
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_auv_param.py
            $<TARGET_FILE:auv-param> ${CMAKE_CURRENT_BINARY_DIR}/auv_param)
  set_tests_properties(auv_param_cli PROPERTIES LABELS "cli;params" TIMEOUT 120)
endif()

# The parameter messages' layout in firmware/protocol/auv.dbc (ParamReq, ParamAck: value tables
# against ParamOp / ParamReason, binary32 values bit for bit, both directions) is checked by
# dbc_check (tests/protocol) with every other message.

# auv-param over a real vcan (label hil: natively or in tools/can-run.sh's VM) against
# param-node, the firmware's ParamServer on SocketCAN.
if(TARGET auv_hal_socketcan AND TARGET auv-param AND COMMAND auv_add_can_test)
  set(AUV_CAN_RUN ${PROJECT_SOURCE_DIR}/tools/can-run.sh)  # read by auv_add_can_test (tests/hil)
  add_executable(param-node param_node.cpp)
  target_link_libraries(param-node PRIVATE auv_app auv_hal_socketcan auv_hal_posix auv_assert_abort)
  auv_host_flags(param-node)
  auv_add_can_test(NAME hil_auv_param
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/hil_auv_param.sh $<TARGET_FILE:param-node> $<TARGET_FILE:auv-param>
    TIMEOUT 300 LABELS params)
endif()
