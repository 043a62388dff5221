# SPDX-License-Identifier: Apache-2.0
# Static analysis of the firmware code as a test, so every CI run runs it (docs/architecture.md, "Build").
add_test(NAME lint COMMAND ${PROJECT_SOURCE_DIR}/tools/lint.sh ${PROJECT_BINARY_DIR})
set_tests_properties(lint PROPERTIES LABELS "lint" SKIP_RETURN_CODE 77 TIMEOUT 600)
