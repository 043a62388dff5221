#!/usr/bin/env bash
# Static analysis of the firmware code (core/, hal/, firmware/): cppcheck and clang-tidy with
# the project's .clang-tidy, every finding an error. Needs a configured host build for the
# compile database.
#   tools/lint.sh [BUILD_DIR]     (default build/host)
# SPDX-License-Identifier: Apache-2.0
set -euo pipefail
if [[ "${1:-}" == "-h" || "${1:-}" == "--help" ]]; then
  awk 'NR > 1 && /^#/ { if (!/SPDX-License-Identifier/) { sub(/^# ?/, ""); print } next } NR > 1 { exit }' "$0"; exit 0
fi
cd "$(dirname "$0")/.."
build=${1:-build/host}
[[ -f "$build/compile_commands.json" ]] || { echo "lint: no $build/compile_commands.json (configure first)" >&2; exit 2; }
command -v cppcheck >/dev/null || { echo "lint: cppcheck not installed" >&2; exit 77; }
command -v clang-tidy >/dev/null || { echo "lint: clang-tidy not installed" >&2; exit 77; }
# Library sources only: the *_main.cpp host programs are tools around the firmware, not it.
mapfile -t srcs < <(ls core/src/*.cpp firmware/app/src/*.cpp hal/memory/src/*.cpp hal/posix/src/*.cpp \
                       hal/socketcan/src/*.cpp 2>/dev/null | grep -v '_main\.cpp$')
echo "lint: cppcheck on ${#srcs[@]} files"
cppcheck --enable=warning,performance,portability --std=c++17 --language=c++ --inline-suppr \
  --error-exitcode=1 -q --suppress=missingIncludeSystem \
  -I core/include -I hal/include -I hal/memory/include -I hal/posix/include \
  -I hal/socketcan/include -I firmware/app/include "${srcs[@]}"
echo "lint: clang-tidy on ${#srcs[@]} files"
rc=0
out=$(clang-tidy -p "$build" --quiet "${srcs[@]}" 2>&1) || rc=$?
grep -v "warnings generated" <<<"$out" || true
# clang-tidy's exit status is the verdict (WarningsAsErrors).
[[ $rc -eq 0 ]] || { echo "lint: clang-tidy found problems" >&2; exit 1; }
echo "lint: clean"
