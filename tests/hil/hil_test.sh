#!/usr/bin/env bash
# The CTest cases of the HIL runs (tests/hil/CMakeLists.txt). Each runs on this host and, for
# the parts that need a vcan, calls tools/can-run.sh (native vcan, else the VM) once.
#
#   hil_test.sh lockstep      --build B --out O --timeout S SCENARIO...
#       auv-sim in-process into O/inproc, then both programs over vcan in lockstep
#       (tools/hil-run.sh, one VM boot for every case) into O/hil; the JSON lines and CSVs must
#       be identical (tools/hil_compare.py lockstep). The candump logs stay in O/hil.
#   hil_test.sh realtime      --build B --out O --timeout S [--rate-hz N] [--duration S] SCENARIO
#       the realtime run over vcan: zero missed deadlines, latency reported; with zero misses the
#       CSV must also equal the in-process run of the same duration.
#   hil_test.sh replay-hil    --build B --out O SCENARIO...
#       auv-replay --expect-commands on each candump log the lockstep test left in O/hil.
#   hil_test.sh replay-inproc --build B --out O SCENARIO...
#       no vcan: auv-sim --log writes the frames crossing its in-memory bus; the logged run must
#       give the plain run's CSVs; each log must replay bit for bit, and a wrong scalar or one
#       flipped byte in the log must be reported as a mismatch.
# Exit 0 pass, 1 fail, 77 skipped (no vcan and no VM here, or no log to replay).
# SPDX-License-Identifier: Apache-2.0
set -uo pipefail

me=hil_test
src=$(cd -- "$(dirname -- "${BASH_SOURCE[0]}")/../.." && pwd)
readonly kPython=/usr/bin/python3

cmd=${1:-}
shift || true
build="" out="" timeout_s=600 rate_hz=20 duration_s=30
scenarios=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --build) build=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --timeout) timeout_s=$2; shift 2 ;;
    --rate-hz) rate_hz=$2; shift 2 ;;
    --duration) duration_s=$2; shift 2 ;;
    *) scenarios+=("$1"); shift ;;
  esac
done
[[ -n $build && -n $out && ${#scenarios[@]} -gt 0 ]] || { echo "$me: usage: see the header of $0" >&2; exit 2; }
sim=$build/sim_host/auv-sim
replay=$build/sim_host/hil/auv-replay

scenario_name() { sed -n 's/^[[:space:]]*name[[:space:]]*=[[:space:]]*\([^[:space:]#]*\).*/\1/p' "$1" | head -n 1; }

# Runs tools/hil-run.sh through can-run.sh into $out/hil; returns its status (77: skipped).
hil_run() {
  rm -rf "$out/hil"
  mkdir -p "$out/hil"
  local t0 t1 rc
  t0=$(date +%s.%N)
  "$src/tools/can-run.sh" --verbose --timeout "$timeout_s" --out "$out/hil" -- \
    "$src/tools/hil-run.sh" --build "$build" "$@"
  rc=$?
  t1=$(date +%s.%N)
  echo "$me: HIL run: exit $rc, $(echo "$t1 - $t0" | bc) s wall ($(cat "$out/hil/run-info.txt" 2>/dev/null || echo 'no run info'))"
  return "$rc"
}

print_logs() {
  local f
  echo "$me: candump logs of this run (kept with the results):"
  for f in "$out"/hil/*.candump.log; do
    [[ -e $f ]] && echo "  $f ($(wc -l <"$f") frames)"
  done
}

case "$cmd" in
  lockstep)
    rm -rf "$out/inproc"
    mkdir -p "$out/inproc"
    "$sim" --json --no-plots --out "$out/inproc" "${scenarios[@]}" >"$out/inproc/results.json" 2>"$out/inproc/auv-sim.log" ||
      { echo "$me: auv-sim failed:"; cat "$out/inproc/auv-sim.log"; exit 1; }
    hil_run --mode lockstep "${scenarios[@]}"
    rc=$?
    [[ $rc -ne 77 ]] || exit 77
    print_logs
    "$kPython" "$src/tools/hil_compare.py" lockstep --ref "$out/inproc" --hil "$out/hil"
    cmp_rc=$?
    [[ $rc -eq 0 ]] || echo "$me: FAIL: a program of the HIL run exited non-zero (see $out/hil/exit-codes.txt)"
    [[ $rc -eq 0 && $cmp_rc -eq 0 ]]
    exit $?
    ;;
  realtime)
    scn=${scenarios[0]}
    name=$(scenario_name "$scn")
    mkdir -p "$out/inproc"
    sed "s/^duration_s[[:space:]]*=.*/duration_s = $duration_s/" "$scn" >"$out/inproc/$name.scn"
    "$sim" --controller ntsm --no-plots --out "$out/inproc" "$out/inproc/$name.scn" >/dev/null 2>&1
    # One realtime run and its checks; returns 0 pass, 1 fail, 77 skipped.
    realtime_once() {
      hil_run --mode realtime --rate-hz "$rate_hz" --duration "$duration_s" --controller ntsm --max-missed 1000000 "$scn"
      local rc=$?
      [[ $rc -ne 77 ]] || return 77
      print_logs
      # The requirement is zero missed deadlines at 20 Hz (docs/hil.md). Natively that is the
      # assertion. In the TCG VM the controller answers in well under a millisecond (median), but
      # the whole VM stalls now and then when the host is busy (seen: one 50+ ms stall in 30 s
      # while other jobs compiled), and the plant then sends a sample late: there the assertion
      # is zero deadlines missed by the controller (no answer within a period of the actual
      # send) and at most 1 % in all, and every miss is printed as a WARNING with its cause.
      local limits
      if grep -q '^mode=vm' "$out/hil/run-info.txt" 2>/dev/null; then
        limits=(--max-missed $((rate_hz * duration_s / 100)) --max-missed-by-controller 0)
      else
        limits=(--max-missed 0 --max-missed-by-controller 0)
      fi
      "$kPython" "$src/tools/hil_compare.py" realtime --hil "$out/hil" "${limits[@]}"
      local rt_rc=$?
      # With every deadline met the plant integrated exactly the lockstep commands: the CSV must
      # equal the in-process run of the same duration.
      local csv_rc=0
      if [[ $rt_rc -eq 0 && $(grep -o '"missed_deadlines": [0-9]*' "$out/hil/results.json") == '"missed_deadlines": 0' ]]; then
        if "$kPython" "$src/tools/hil_compare.py" csv "$out/inproc/${name}_ntsm_double.csv" "$out/hil/${name}_ntsm_double.csv"; then
          echo "ok   realtime CSV identical to the in-process run of $duration_s s"
        else
          echo "FAIL realtime CSV differs from the in-process run although no deadline was missed"
          csv_rc=1
        fi
      fi
      [[ $rc -eq 0 && $rt_rc -eq 0 && $csv_rc -eq 0 ]]
    }
    realtime_once
    rc=$?
    # In the VM a failed run is repeated once (emulation stalls are not the controller's); both
    # runs are printed above, and the second must pass on its own. Natively there is no repeat.
    if [[ $rc -eq 1 ]] && grep -q '^mode=vm' "$out/hil/run-info.txt" 2>/dev/null; then
      mv "$out/hil" "$out/hil-first-attempt"
      echo "WARNING: realtime run in the VM failed; repeating once (first attempt kept in $out/hil-first-attempt)"
      realtime_once
      rc=$?
    fi
    exit $rc
    ;;
  replay-hil)
    failed=0 n=0
    for scn in "${scenarios[@]}"; do
      name=$(scenario_name "$scn")
      for law in ntsm ladrc; do
        log=$out/hil/${name}_${law}_double.candump.log
        if [[ ! -s $log ]]; then echo "$me: no $log (the lockstep HIL test did not run)"; continue; fi
        n=$((n + 1))
        "$replay" --log "$log" --scenario "$scn" --controller "$law" --expect-commands || failed=1
      done
    done
    [[ $n -gt 0 ]] || { echo "SKIP: no candump log to replay"; exit 77; }
    exit "$failed"
    ;;
  replay-inproc)
    rm -rf "$out"
    mkdir -p "$out/plain" "$out/logged" "$out/logs"
    failed=0
    for scalar in double float fixed; do
      "$sim" --scalar "$scalar" --no-plots --out "$out/plain" "${scenarios[@]}" >/dev/null 2>&1 || failed=1
      "$sim" --scalar "$scalar" --no-plots --out "$out/logged" --log "$out/logs" "${scenarios[@]}" >/dev/null 2>&1 || failed=1
    done
    for f in "$out"/plain/*.csv; do
      if cmp -s "$f" "$out/logged/${f##*/}"; then echo "ok   logged run = plain run: ${f##*/}"
      else echo "FAIL logged run differs from the plain run: ${f##*/}"; failed=1; fi
    done
    for scn in "${scenarios[@]}"; do
      name=$(scenario_name "$scn")
      for scalar in double float fixed; do
        for law in ntsm ladrc; do
          "$replay" --log "$out/logs/${name}_${law}_${scalar}.log" --scenario "$scn" --controller "$law" \
            --scalar "$scalar" --expect-commands || failed=1
        done
      done
    done
    # The comparison must be able to fail: the wrong scalar, and one flipped bit in one command.
    name=$(scenario_name "${scenarios[0]}")
    log=$out/logs/${name}_ntsm_double.log
    if "$replay" --log "$log" --scenario "${scenarios[0]}" --scalar float --expect-commands >/dev/null 2>&1; then
      echo "FAIL replaying a double log with the float controller reported no mismatch"; failed=1
    else
      echo "ok   the float controller does not reproduce the double run's commands (mismatch reported)"
    fi
    awk 'BEGIN { done = 0 } !done && / 121#/ && NR > 1000 { sub(/#../, "#00"); done = 1 } { print }' "$log" >"$out/tampered.log"
    if cmp -s "$log" "$out/tampered.log"; then echo "FAIL could not tamper with the log"; failed=1
    elif "$replay" --log "$out/tampered.log" --scenario "${scenarios[0]}" --expect-commands; then
      echo "FAIL a log with one altered thruster frame replayed as identical"; failed=1
    else
      echo "ok   one altered thruster frame in the log is reported"
    fi
    exit "$failed"
    ;;
  *)
    echo "$me: unknown command '$cmd' (lockstep, realtime, replay-hil, replay-inproc)" >&2
    exit 2
    ;;
esac
