#!/usr/bin/env bash
# Runs a command where a SocketCAN vcan interface exists: natively when this host has (or can
# create) one, else inside tools/vcan-vm.sh's throwaway VM, else exits 77 with the reason.
# SPDX-License-Identifier: Apache-2.0
set -euo pipefail

readonly kSkip=77 kUsage=2 kTimeout=124
me=can-run
tools_dir=$(cd -- "$(dirname -- "${BASH_SOURCE[0]}")" && pwd)

usage() {
  cat <<'EOF'
usage: tools/can-run.sh [--iface NAME] [--out DIR] [--timeout S] [--native|--vm] -- COMMAND [ARGS...]

Runs COMMAND with a real SocketCAN vcan interface available and the same contract both ways:
  native  this host's vcan0 (or --iface) exists, or tools/vcan-up.sh can create it
  vm      otherwise tools/vcan-vm.sh boots a throwaway VM with one (see its --help)
COMMAND writes results into $AUV_VM_OUT (= --out DIR, the same path on the host) and reads
the interface name from $AUV_VM_IFACE; $AUV_CAN_RUN_MODE says native or vm.

options:
  --iface NAME   vcan interface (default vcan0; repeat for more)
  --out DIR      results directory (default: a temporary one, deleted afterwards)
  --timeout S    limit for COMMAND (native) or boot + COMMAND (vm), seconds (default 300)
  --native       only run natively; 77 if no vcan here
  --vm           always use the VM (also: AUV_CAN_RUN_MODE=vm in the environment)
  --verbose      say which way it runs and pass --verbose to vcan-vm.sh
  -h, --help     this text

exit status: COMMAND's; 77 if neither way is possible (one line says why); 124 on timeout;
125 if the VM failed; 2 on bad usage.
EOF
}

die() { echo "$me: $2" >&2; exit "$1"; }

ifaces=()
out_dir=""
timeout_s=300
mode=${AUV_CAN_RUN_MODE:-auto}
verbose=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    --iface) [[ $# -ge 2 ]] || die "$kUsage" "--iface needs a name"; ifaces+=("$2"); shift 2 ;;
    --out) [[ $# -ge 2 ]] || die "$kUsage" "--out needs a directory"; out_dir=$2; shift 2 ;;
    --timeout) [[ $# -ge 2 ]] || die "$kUsage" "--timeout needs seconds"; timeout_s=$2; shift 2 ;;
    --native) mode=native; shift ;;
    --vm) mode=vm; shift ;;
    --verbose) verbose=1; shift ;;
    -h|--help) usage; exit 0 ;;
    --) shift; break ;;
    *) usage >&2; die "$kUsage" "unknown argument '$1' (COMMAND goes after --)" ;;
  esac
done
[[ $# -gt 0 ]] || { usage >&2; die "$kUsage" "no COMMAND given"; }
[[ ${#ifaces[@]} -gt 0 ]] || ifaces=(vcan0)
[[ $timeout_s =~ ^[1-9][0-9]*$ ]] || die "$kUsage" "'$timeout_s' is not a positive integer"
case "$mode" in auto|native|vm) ;; *) die "$kUsage" "AUV_CAN_RUN_MODE must be auto, native or vm" ;; esac

native_reason=""
if [[ $mode != vm ]]; then
  if native_reason=$("$tools_dir/vcan-up.sh" "${ifaces[@]}" 2>&1 >/dev/null); then
    [[ $verbose -eq 0 ]] || echo "$me: native, ${ifaces[*]} on this host" >&2
    own_out=0
    if [[ -z $out_dir ]]; then out_dir=$(mktemp -d "${TMPDIR:-/tmp}/can-run.XXXXXX"); own_out=1; fi
    mkdir -p "$out_dir"
    out_dir=$(cd -- "$out_dir" && pwd -P)
    # timeout(1) runs COMMAND in its own process group; forward Ctrl-C and kills to it.
    AUV_VM_OUT=$out_dir AUV_VM_IFACE=${ifaces[0]} AUV_CAN_RUN_MODE=native \
      timeout -k 5 "$timeout_s" "$@" </dev/null &
    child=$!
    trap 'kill -TERM "$child" 2>/dev/null' INT TERM HUP
    set +e
    wait "$child"
    rc=$?
    while kill -0 "$child" 2>/dev/null; do wait "$child"; rc=$?; done
    set -e
    trap - INT TERM HUP
    if [[ $own_out -eq 1 ]]; then rm -rf "$out_dir"; fi
    if [[ $rc -eq 124 ]]; then die "$kTimeout" "timed out after ${timeout_s}s"; fi
    exit "$rc"
  fi
  if [[ $mode == native ]]; then die "$kSkip" "skip: no native vcan: ${native_reason:-unknown}"; fi
fi

vm_args=(--timeout "$timeout_s")
for i in "${ifaces[@]}"; do vm_args+=(--iface "$i"); done
if [[ -n $out_dir ]]; then vm_args+=(--out "$out_dir"); fi
if [[ $verbose -eq 1 ]]; then
  vm_args+=(--verbose)
  echo "$me: vm (${native_reason:-forced})" >&2
fi
# Checks the VM's prerequisites (and fills its cache) first, so a skip names both reasons.
if ! vm_reason=$("$tools_dir/vcan-vm.sh" --prepare 2>&1 >/dev/null); then
  vm_reason=$(printf '%s' "$vm_reason" | tail -n 1)
  die "$kSkip" "skip: ${native_reason:+no native vcan (${native_reason#vcan-up: }); }${vm_reason}"
fi
exec env AUV_CAN_RUN_MODE=vm "$tools_dir/vcan-vm.sh" "${vm_args[@]}" -- "$@"
