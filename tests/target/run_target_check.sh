#!/usr/bin/env bash
# CTest driver of the target tests (tests/target/CMakeLists.txt).
#   run_target_check.sh selftest BOARD IMAGE HOST_REFERENCE WORKDIR [--float]
#       runs the self-test image under QEMU and the host reference, compares them
#   run_target_check.sh bench BOARD IMAGE WORKDIR [PARTS_TARGET]
#       runs the benchmark image twice with instruction counting; passes if the image reports OK
#       and both runs give identical per-interval counts (the counts are deterministic); prints
#       the per-case table. With PARTS_TARGET (m4f, m3), a third run profiles the recorded case
#       and prints the step part by part (tools/insn-profile.py --parts); fails if more than 20
#       instructions a step belong to no part.
# SPDX-License-Identifier: Apache-2.0
set -uo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
run="$here/../../tools/run-qemu.sh"
mode=$1 board=$2 image=$3
[[ -f "$image" ]] || { echo "FAIL: no image $image (did the build fixture run?)"; exit 1; }
case "$mode" in
  selftest)
    host=$4 work=$5 flag=${6:-}
    mkdir -p "$work"
    "$run" --board "$board" "$image" --timeout 120 >"$work/target.txt" ||
      { echo "FAIL: $image exited $?"; tail -5 "$work/target.txt"; exit 1; }
    "$host" >"$work/host.txt" || { echo "FAIL: host reference exited $?"; exit 1; }
    grep -E '^(info|digest|auv-selftest)' "$work/target.txt"
    python3 "$here/compare_selftest.py" "$work/target.txt" "$work/host.txt" $flag
    ;;
  bench)
    work=$4
    mkdir -p "$work"
    for i in 1 2; do
      "$run" --board "$board" "$image" --timeout 120 --insn-count --insn-out "$work/insn$i.txt" \
        >"$work/console$i.txt" 2>"$work/plugin$i.txt" ||
        { echo "FAIL: $image exited $?"; tail -5 "$work/console$i.txt"; exit 1; }
    done
    if ! cmp -s "$work/insn1.txt" "$work/insn2.txt"; then
      echo "FAIL: instruction counts differ between two runs"; exit 1
    fi
    python3 "$here/bench_report.py" "$work/console1.txt" "$work/insn1.txt" --check || exit 1
    if [[ -n "${5:-}" ]]; then
      range=$(python3 "$here/bench_report.py" --range step.sequence "$work/console1.txt") || exit 1
      "$run" --board "$board" "$image" --timeout 120 --insn-count --insn-profile "$work/profile.txt" \
        --profile-intervals "$range" >"$work/console3.txt" 2>"$work/plugin3.txt" ||
        { echo "FAIL: the profiling run of $image exited $?"; exit 1; }
      python3 "$here/../../tools/insn-profile.py" "$image" "$work/profile.txt" --per "${range#*:}" \
        --parts "$5" --max-unattributed 20 || { echo "FAIL: the step's parts"; exit 1; }
    fi
    echo "PASS: $(wc -l <"$work/insn1.txt") intervals, identical in two runs"
    ;;
  *) echo "usage: see the header of $0"; exit 2 ;;
esac
