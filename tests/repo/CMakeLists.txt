# SPDX-License-Identifier: Apache-2.0
# Repository hygiene, in the default test set: every source file carries the SPDX line
# (docs/architecture.md, "Licensing"), spdx-check.py --fix is safe and idempotent, and every
# tool's --help is clean; tools/stack-usage.py's cross-check reads the right compiler files.
add_test(NAME spdx_check
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/spdx-check.py --root ${PROJECT_SOURCE_DIR})
add_test(NAME spdx_fix
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_spdx_fix.py
                 ${PROJECT_SOURCE_DIR}/tools/spdx-check.py)
add_test(NAME tools_help
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_tools_help.py ${PROJECT_SOURCE_DIR}/tools)
add_test(NAME stack_usage_ci_files
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_stack_usage_ci.py
                 ${PROJECT_SOURCE_DIR}/tools/stack-usage.py)
# The step-parts picture (tools/plot-step-parts.py) from insn-profile.py's figures, and its
# errors (needs python3-matplotlib, which tools/setup.sh installs).
add_test(NAME plot_step_parts
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_plot_step_parts.py ${PROJECT_SOURCE_DIR}/tools)
set_tests_properties(spdx_check spdx_fix tools_help stack_usage_ci_files plot_step_parts PROPERTIES LABELS "repo")
