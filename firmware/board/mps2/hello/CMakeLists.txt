# SPDX-License-Identifier: Apache-2.0
# auv-hello: banner, Eigen smoke test, timed loop. Links auv_core to prove the core links into
# a target image.
firmware_target_image(auv-hello SOURCES main.cpp LIBS auv_core)
