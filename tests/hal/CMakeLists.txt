# SPDX-License-Identifier: Apache-2.0
# HAL port tests: the in-memory bus (every target), the POSIX clock and the SocketCAN port
# (host only; against the real kernel's error paths, against a fake kernel made by wrapping
# the port's system calls at link time, and against vcan0 when the kernel has it).
auv_add_cpputest(NAME test_hal_memory
  SOURCES test_memory_can.cpp
  LIBS auv_hal_memory
  LABELS hal)

if(TARGET auv_hal_posix)
  auv_add_cpputest(NAME test_hal_posix SOURCES test_posix_clock.cpp LIBS auv_hal_posix LABELS hal)
endif()

if(TARGET auv_hal_socketcan)
  auv_add_cpputest(NAME test_hal_socketcan SOURCES test_socketcan.cpp LIBS auv_hal_socketcan LABELS hal)
  auv_add_cpputest(NAME test_hal_socketcan_fake SOURCES test_socketcan_fake.cpp LIBS auv_hal_socketcan
    LABELS hal)
  target_link_options(test_hal_socketcan_fake PRIVATE
    "LINKER:--wrap=socket,--wrap=ioctl,--wrap=setsockopt,--wrap=bind,--wrap=send")
  # The port on a real vcan0 (natively or in the VM): tests/hil, hil_socketcan_port.
endif()

# Gap-closing suite of the mutation campaign (docs/mutation.md): the HAL's contracts at their edges.
auv_add_cpputest(NAME test_hal_edges SOURCES test_hal_edges.cpp LIBS auv_hal_memory LABELS hal)
