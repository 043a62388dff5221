# SPDX-License-Identifier: Apache-2.0
# The firmware's control path allocates nothing, in every scalar (heap_probe.hpp).
auv_add_cpputest(NAME test_no_heap SOURCES test_no_heap.cpp LIBS auv_app auv_hal_memory)
