#!/usr/bin/env bash
# CTest check of the instruction-counting plugin on auv-hello (see hello/main.cpp): the image
# measures an empty interval and loops of 1000, 2000 and 4000 iterations. Passes if two runs
# give identical counts and the loop counts are exactly linear in the iteration count.
#   insn_count_check.sh RUN_QEMU BOARD IMAGE WORKDIR
# SPDX-License-Identifier: Apache-2.0
set -euo pipefail
run=$1 board=$2 image=$3 work=$4
mkdir -p "$work"
for i in 1 2; do
  "$run" --board "$board" "$image" --timeout 60 --insn-count --insn-out "$work/run$i.txt" >/dev/null
done
if ! cmp -s "$work/run1.txt" "$work/run2.txt"; then
  echo "FAIL: counts differ between runs:"; paste "$work/run1.txt" "$work/run2.txt"; exit 1
fi
mapfile -t c <"$work/run1.txt"
if [[ ${#c[@]} -ne 4 ]]; then echo "FAIL: expected 4 intervals, got ${#c[@]}"; exit 1; fi
per_1000=$((c[2] - c[1]))
fixed=$((c[1] - per_1000))  # call and loop set-up, independent of the iteration count
echo "empty=${c[0]} n1000=${c[1]} n2000=${c[2]} n4000=${c[3]} (per 1000 iterations $per_1000, fixed $fixed)"
if [[ $per_1000 -le 0 || $((c[3] - c[2])) -ne $((2 * per_1000)) ||
      $fixed -lt ${c[0]} || $fixed -ge $per_1000 ]]; then
  echo "FAIL: counts are not linear in the iteration count"; exit 1
fi
echo "PASS: deterministic and linear"
