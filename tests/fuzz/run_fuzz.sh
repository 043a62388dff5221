#!/bin/sh
# run_fuzz.sh EXE SEED_DIR WORK_DIR [libFuzzer flags...]
# One bounded fuzz run for CTest: EXE reads the checked-in seeds (never written to) and keeps
# what it finds new in WORK_DIR/corpus; a finding leaves its reproducer in WORK_DIR/artifacts
# and makes the exit status non-zero. Replay one with: EXE WORK_DIR/artifacts/crash-...
# SPDX-License-Identifier: Apache-2.0
set -eu
if [ $# -lt 3 ]; then echo "usage: run_fuzz.sh EXE SEED_DIR WORK_DIR [libFuzzer flags...]" >&2; exit 2; fi
exe=$1; seeds=$2; work=$3; shift 3
if [ ! -x "$exe" ]; then echo "run_fuzz: $exe is not built (cmake --preset fuzz && cmake --build --preset fuzz)" >&2; exit 2; fi
if [ ! -d "$seeds" ]; then echo "run_fuzz: no seed corpus $seeds" >&2; exit 2; fi
rm -rf "$work"
mkdir -p "$work/corpus" "$work/artifacts"
status=0
"$exe" -timeout=10 -rss_limit_mb=2048 -error_exitcode=1 -timeout_exitcode=1 -print_final_stats=1 \
  -artifact_prefix="$work/artifacts/" "$@" "$work/corpus" "$seeds" || status=$?
if [ "$status" -ne 0 ]; then
  for f in "$work"/artifacts/*; do
    [ -e "$f" ] && echo "run_fuzz: finding, reproducer $f (replay: $exe $f)"
  done
  exit 1
fi
