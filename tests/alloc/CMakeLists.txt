# SPDX-License-Identifier: Apache-2.0
auv_add_cpputest(NAME test_allocation SOURCES test_allocation.cpp LIBS auv_core LABELS alloc)
