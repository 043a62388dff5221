# SPDX-License-Identifier: Apache-2.0
# auv-fw: the control task on the R5F with the CANPS driver (fw_main.cpp). Its lockstep feeder is
# auv-ctl's (firmware/app/include/auv/app/lockstep.hpp), so that the image and auv-ctl follow one
# set of lockstep rules.
zynqmp_r5_image(auv-fw SOURCES fw_main.cpp LIBS auv_app auv_hal_canps auv_core STACK_SIZE 32768)
# The same image with the LADRC law (the paper's comparison), for the FIL runs of both laws.
zynqmp_r5_image(auv-fw-ladrc SOURCES fw_main.cpp LIBS auv_app auv_hal_canps auv_core STACK_SIZE 32768)
target_compile_definitions(auv-fw-ladrc PRIVATE AUV_FW_LAW_LADRC=1)
