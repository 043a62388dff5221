#!/usr/bin/env bash
# One hardware-in-the-loop run per case, next to a SocketCAN interface: candump -L records the
# bus, auv-ctl (the controller) runs in the background, auv-plant (the plant) runs in the
# foreground, then the exit codes are collected and candump is stopped. Meant to run where the
# interface exists: natively, or inside tools/can-run.sh (which gives $AUV_VM_IFACE, $AUV_VM_OUT).
# SPDX-License-Identifier: Apache-2.0
set -euo pipefail

readonly kUsage=2
me=hil-run

usage() {
  cat <<'EOF'
usage: tools/hil-run.sh --build DIR [options] SCENARIO...

For each SCENARIO and each controller: starts `candump -L IFACE`, starts auv-ctl, runs
auv-plant, waits for auv-ctl to stop by itself (it does once the plant has gone quiet), stops
candump. Results in OUT (one set per case <scenario>_<controller>_<scalar>):
  CASE.csv, CASE.latency.csv   auv-plant's CSV (auv-sim's format) and, realtime, per-sample latency
  CASE.candump.log             every frame on the bus during the case (candump -L)
  CASE.ctl.log, CASE.plant.log the two programs' stderr
  results.json                 auv-plant --json lines, one per case
  exit-codes.txt               "CASE plant=RC ctl=RC candump=RC" per case

options:
  --build DIR               build tree with sim_host/hil/auv-ctl and sim_host/auv-plant
  --iface NAME              interface (default $AUV_VM_IFACE, else vcan0)
  --out DIR                 results (default $AUV_VM_OUT, else ./hil-out)
  --mode lockstep|realtime  (default lockstep)
  --controller LIST         comma-separated, of ntsm,ladrc (default ntsm,ladrc)
  --scalar double|float     (default double)
  --rate-hz N               control rate for both programs (default: the scenario's)
  --duration S              simulated time (plant), overrides the scenarios'
  --max-missed N            passed to auv-plant (default 0)
  -h, --help                this text

exit status: 0 every case's programs exited 0; 1 otherwise; 2 bad usage.
EOF
}

die() { echo "$me: $2" >&2; exit "$1"; }

build=""
iface=${AUV_VM_IFACE:-vcan0}
out=${AUV_VM_OUT:-./hil-out}
mode=lockstep
controllers=ntsm,ladrc
scalar=double
rate_args=()
duration_args=()
max_missed=0
scenarios=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --build) [[ $# -ge 2 ]] || die "$kUsage" "--build needs a directory"; build=$2; shift 2 ;;
    --iface) [[ $# -ge 2 ]] || die "$kUsage" "--iface needs a name"; iface=$2; shift 2 ;;
    --out) [[ $# -ge 2 ]] || die "$kUsage" "--out needs a directory"; out=$2; shift 2 ;;
    --mode) [[ $# -ge 2 ]] || die "$kUsage" "--mode needs a value"; mode=$2; shift 2 ;;
    --controller) [[ $# -ge 2 ]] || die "$kUsage" "--controller needs a list"; controllers=$2; shift 2 ;;
    --scalar) [[ $# -ge 2 ]] || die "$kUsage" "--scalar needs a value"; scalar=$2; shift 2 ;;
    --rate-hz) [[ $# -ge 2 ]] || die "$kUsage" "--rate-hz needs a value"; rate_args=(--rate-hz "$2"); shift 2 ;;
    --duration) [[ $# -ge 2 ]] || die "$kUsage" "--duration needs a value"; duration_args=(--duration "$2"); shift 2 ;;
    --max-missed) [[ $# -ge 2 ]] || die "$kUsage" "--max-missed needs a count"; max_missed=$2; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    --) shift; scenarios+=("$@"); break ;;
    -*) usage >&2; die "$kUsage" "unknown option '$1'" ;;
    *) scenarios+=("$1"); shift ;;
  esac
done
[[ -n $build ]] || { usage >&2; die "$kUsage" "--build DIR is required"; }
[[ ${#scenarios[@]} -gt 0 ]] || { usage >&2; die "$kUsage" "no SCENARIO given"; }
case "$mode" in lockstep|realtime) ;; *) die "$kUsage" "--mode must be lockstep or realtime" ;; esac
ctl=$build/sim_host/hil/auv-ctl
plant=$build/sim_host/auv-plant
for p in "$ctl" "$plant"; do [[ -x $p ]] || die "$kUsage" "$p not found (build it first)"; done
command -v candump >/dev/null || die "$kUsage" "candump not found (apt-get install can-utils)"
for s in "${scenarios[@]}"; do [[ -r $s ]] || die "$kUsage" "cannot read scenario $s"; done
mkdir -p "$out"
: >"$out/results.json"
: >"$out/exit-codes.txt"
echo "mode=${AUV_CAN_RUN_MODE:-native} kernel=$(uname -r) cpus=$(nproc) iface=$iface run=$mode" >"$out/run-info.txt"

# Waits (up to 10 s) until process $1 holds a socket: it is then bound and receiving.
wait_socket() {
  local i
  for ((i = 0; i < 200; i++)); do
    if find "/proc/$1/fd" -lname 'socket:*' 2>/dev/null | grep -q .; then return 0; fi
    kill -0 "$1" 2>/dev/null || return 1
    sleep 0.05
  done
  return 1
}

# Waits up to $2 seconds for process $1 to exit; TERM (then KILL) it after that. Sets reaped_rc.
reaped_rc=0
reap() {
  local pid=$1 limit=$2 i
  for ((i = 0; i < limit * 20; i++)); do
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.05
  done
  if kill -0 "$pid" 2>/dev/null; then
    echo "$me: process $pid still running after ${limit}s: stopping it" >&2
    kill -TERM "$pid" 2>/dev/null || true
    sleep 1
    kill -KILL "$pid" 2>/dev/null || true
  fi
  set +e
  wait "$pid"
  reaped_rc=$?
  set -e
}

bg_pids=()
# shellcheck disable=SC2317  # called by the trap
cleanup() { for p in "${bg_pids[@]}"; do kill -TERM "$p" 2>/dev/null || true; done; }
trap cleanup EXIT
trap 'cleanup; exit 130' INT TERM

failed=0
IFS=, read -r -a laws <<<"$controllers"
for scn in "${scenarios[@]}"; do
  name=$(sed -n 's/^[[:space:]]*name[[:space:]]*=[[:space:]]*\([^[:space:]#]*\).*/\1/p' "$scn" | head -n 1)
  [[ -n $name ]] || name=unnamed
  for law in "${laws[@]}"; do
    case=${name}_${law}_${scalar}
    t0=$(date +%s.%N)
    # A large receive buffer (SO_RCVBUFFORCE as root): under TCG candump gets the CPU late, and a
    # log with a lost frame cannot be replayed. -d writes a DROPCOUNT line if it still loses one.
    candump -L -d -r 16777216 "$iface" >"$out/$case.candump.log" 2>"$out/$case.candump.err" &
    dump_pid=$!
    bg_pids+=("$dump_pid")
    wait_socket "$dump_pid" || echo "$me: candump did not start (see $out/$case.candump.err)" >&2
    "$ctl" --can "$iface" --mode "$mode" --scenario "$scn" --controller "$law" --scalar "$scalar" \
      "${rate_args[@]}" >"$out/$case.ctl.log" 2>&1 &
    ctl_pid=$!
    bg_pids+=("$ctl_pid")
    wait_socket "$ctl_pid" || echo "$me: auv-ctl did not open a socket (see $out/$case.ctl.log)" >&2
    set +e
    "$plant" --can "$iface" --mode "$mode" --scenario "$scn" --controller "$law" --scalar "$scalar" \
      "${rate_args[@]}" "${duration_args[@]}" --max-missed "$max_missed" --out "$out" --json \
      >>"$out/results.json" 2>"$out/$case.plant.log"
    plant_rc=$?
    set -e
    # auv-ctl stops once the plant has been quiet for its idle timeout (2 s).
    reap "$ctl_pid" 20
    ctl_rc=$reaped_rc
    # candump may still be behind (its socket buffer holds what it has not written yet): let it
    # catch up, i.e. wait until the log has stopped growing for a second, before stopping it.
    prev=-1
    for ((i = 0; i < 300; i++)); do
      size=$(stat -c %s "$out/$case.candump.log")
      if [[ $size -eq $prev ]]; then break; fi
      prev=$size
      sleep 1
    done
    kill -TERM "$dump_pid" 2>/dev/null || true
    reap "$dump_pid" 5
    dump_rc=$reaped_rc
    [[ $dump_rc -ne 143 ]] || dump_rc=0  # stopped by our TERM, as intended
    bg_pids=()
    t1=$(date +%s.%N)
    echo "$case plant=$plant_rc ctl=$ctl_rc candump=$dump_rc" >>"$out/exit-codes.txt"
    printf '%s: %s (%s): plant %s, ctl %s, candump %s, %d frames logged, %.1f s\n' "$me" "$case" \
      "$mode" "$plant_rc" "$ctl_rc" "$dump_rc" "$(wc -l <"$out/$case.candump.log")" \
      "$(echo "$t1 - $t0" | bc)" >&2
    sed 's/^/  /' "$out/$case.plant.log" "$out/$case.ctl.log" >&2
    # Complete log: one NavAtt frame per sample the plant recorded, and three ThrCmd frames per
    # answered sample in lockstep.
    samples=$(($(wc -l <"$out/$case.csv" 2>/dev/null || echo 1) - 1))
    nav=$(grep -c ' 103#' "$out/$case.candump.log" || true)
    thr=$(grep -cE ' 12[0-2]#' "$out/$case.candump.log" || true)
    if [[ $nav -lt $samples || ($mode == lockstep && $thr -lt $((3 * samples))) ]]; then
      echo "$me: candump log incomplete: $nav NavAtt and $thr ThrCmd frames for $samples samples" >&2
      dump_rc=1
    fi
    if grep -q '^DROPCOUNT' "$out/$case.candump.log"; then
      echo "$me: candump lost frames: $(grep '^DROPCOUNT' "$out/$case.candump.log" | tail -n 1)" >&2
      dump_rc=1
    fi
    if [[ $plant_rc -ne 0 || $ctl_rc -ne 0 || $dump_rc -ne 0 ]]; then failed=1; fi
  done
done
echo "$me: results and candump logs in $out" >&2
exit "$failed"
