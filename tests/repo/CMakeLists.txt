# SPDX-License-Identifier: Apache-2.0
# Repository hygiene, in the default test set: every source file carries the SPDX line
# (docs/architecture.md, "Licensing"), spdx-check.py --fix is safe and idempotent, and every
# tool's --help is clean.
add_test(NAME spdx_check
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/spdx-check.py --root ${PROJECT_SOURCE_DIR})
add_test(NAME spdx_fix
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_spdx_fix.py
                 ${PROJECT_SOURCE_DIR}/tools/spdx-check.py)
add_test(NAME tools_help
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_tools_help.py ${PROJECT_SOURCE_DIR}/tools)
set_tests_properties(spdx_check spdx_fix tools_help PROPERTIES LABELS "repo")
