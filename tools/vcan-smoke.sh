#!/usr/bin/env bash
# Smoke test of the CAN test harness: through tools/can-run.sh (native vcan or the VM), candump
# records a frame sent with cansend, python-can sends and receives, and raw CAN_RAW sockets check
# SO_TIMESTAMP and error frames; then this host checks the files the run left in --out.
# SPDX-License-Identifier: Apache-2.0
set -euo pipefail

readonly kSkip=77 kUsage=2
me=vcan-smoke
tools_dir=$(cd -- "$(dirname -- "${BASH_SOURCE[0]}")" && pwd)
# The Debian interpreter with Debian's python3-can, not whatever python3 comes first in PATH.
readonly kPython=/usr/bin/python3

usage() {
  cat <<'EOF'
usage: tools/vcan-smoke.sh [--out DIR] [--timeout S] [--native|--vm] [--verbose]
       tools/vcan-smoke.sh --guest      (the part that runs beside the vcan; used by the above)

Runs the CAN checks through tools/can-run.sh, then verifies on this host that DIR holds
dump.log with 'vcan0 123#DEADBEEF', checks.txt with every check passed, and a file the
guest created with mode 0600. DIR defaults to a temporary directory, removed on success.

exit status: 0 all checks passed; 1 a check failed; 77 no vcan and no VM here (skip).
EOF
}

# --- the part next to the vcan interface ------------------------------------------------------
guest() {
  local iface=${AUV_VM_IFACE:-vcan0} out=${AUV_VM_OUT:?AUV_VM_OUT is not set} dump_pid i
  [[ -x $kPython ]] || { echo "$me: $kPython not found" >&2; return 1; }
  echo "mode ${AUV_CAN_RUN_MODE:-?} kernel $(uname -r)" >"$out/checks.txt"
  (umask 077 && echo "written by the guest" >"$out/perm-0600.txt")

  candump -L "$iface" >"$out/dump.log" &
  dump_pid=$!
  # candump has no ready signal: wait until it holds a socket.
  for ((i = 0; i < 100; i++)); do
    if find "/proc/$dump_pid/fd" -lname 'socket:*' 2>/dev/null | grep -q .; then break; fi
    sleep 0.05
  done
  cansend "$iface" 123#DEADBEEF

  local py_rc=0
  "$kPython" - "$iface" >>"$out/checks.txt" <<'PY' || py_rc=$?
import socket, struct, sys, time
import can

iface = sys.argv[1]
failed = 0

def report(name, ok, detail=""):
    global failed
    failed += not ok
    print(f"{name} {'ok' if ok else 'FAIL'} {detail}".rstrip())

# python-can, socketcan interface: one bus sends, another receives.
with can.Bus(interface="socketcan", channel=iface) as rx, \
     can.Bus(interface="socketcan", channel=iface) as tx:
    sent = can.Message(arbitration_id=0x1ABCDE, is_extended_id=True, data=[1, 2, 3, 4, 5])
    tx.send(sent)
    got = rx.recv(timeout=5.0)
    report("python_can_rx", got is not None and got.arbitration_id == sent.arbitration_id
           and got.is_extended_id and bytes(got.data) == bytes(sent.data), repr(got))
    if got is not None:
        report("python_can_timestamp", abs(got.timestamp - time.time()) < 5.0,
               f"age_s={time.time() - got.timestamp:.6f}")

# Raw CAN_RAW sockets: SO_TIMESTAMP ancillary data and error frames.
CAN_RAW_ERR_FILTER, SO_TIMESTAMP = 2, getattr(socket, "SO_TIMESTAMP", 29)
CAN_ERR_FLAG, CAN_ERR_BUSOFF, CAN_ERR_MASK = 0x20000000, 0x00000040, 0x1FFFFFFF
frame = struct.Struct("=IB3x8s")

def raw_socket(timeout_s=2.0):
    s = socket.socket(socket.AF_CAN, socket.SOCK_RAW, socket.CAN_RAW)
    s.settimeout(timeout_s)
    s.bind((iface,))
    return s

rx, tx = raw_socket(), raw_socket()
rx.setsockopt(socket.SOL_SOCKET, SO_TIMESTAMP, 1)
before = time.time()
tx.send(frame.pack(0x321, 2, b"\xca\xfe"))
data, anc, _, _ = rx.recvmsg(frame.size, socket.CMSG_SPACE(16))
after = time.time()
stamps = [struct.unpack("=qq", d[:16]) for lvl, typ, d in anc
          if lvl == socket.SOL_SOCKET and typ == SO_TIMESTAMP]
if stamps:
    ts = stamps[0][0] + stamps[0][1] * 1e-6
    report("so_timestamp", before - 0.001 <= ts <= after + 0.001,
           f"stamp_minus_send_us={(ts - before) * 1e6:.0f} recv_minus_stamp_us={(after - ts) * 1e6:.0f}")
else:
    report("so_timestamp", False, "no SCM_TIMESTAMP control message")

# Error frames: delivered only to sockets whose CAN_RAW_ERR_FILTER asks for their class.
err_rx, plain_rx = raw_socket(), raw_socket(0.3)
err_rx.setsockopt(socket.SOL_CAN_RAW, CAN_RAW_ERR_FILTER, struct.pack("=I", CAN_ERR_MASK))
tx.send(frame.pack(CAN_ERR_FLAG | CAN_ERR_BUSOFF, 8, bytes(8)))
can_id, _, _ = frame.unpack(err_rx.recv(frame.size))
report("error_frame_rx", can_id == CAN_ERR_FLAG | CAN_ERR_BUSOFF, f"can_id=0x{can_id:08X}")
try:
    plain_rx.recv(frame.size)
    report("error_frame_filtered", False, "socket without CAN_RAW_ERR_FILTER got it")
except socket.timeout:
    report("error_frame_filtered", True)

# CAN FD (vcan's MTU is CANFD_MTU).
with can.Bus(interface="socketcan", channel=iface, fd=True) as fd_rx, \
     can.Bus(interface="socketcan", channel=iface, fd=True) as fd_tx:
    fd_tx.send(can.Message(arbitration_id=0x42, is_fd=True, bitrate_switch=True, data=bytes(range(64))))
    got = fd_rx.recv(timeout=5.0)
    report("canfd_rx", got is not None and got.is_fd and bytes(got.data) == bytes(range(64)))

sys.exit(1 if failed else 0)
PY

  # Give candump time to write the frame, then stop it.
  for ((i = 0; i < 100; i++)); do
    if grep -q '123#DEADBEEF' "$out/dump.log"; then break; fi
    sleep 0.05
  done
  kill "$dump_pid" 2>/dev/null || true
  wait "$dump_pid" 2>/dev/null || true
  return "$py_rc"
}

# --- host side ---------------------------------------------------------------------------------
out_dir=""
run_args=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --guest) guest; exit $? ;;
    --out) [[ $# -ge 2 ]] || { echo "$me: --out needs a directory" >&2; exit "$kUsage"; }
           out_dir=$2; shift 2 ;;
    --timeout) [[ $# -ge 2 ]] || { echo "$me: --timeout needs seconds" >&2; exit "$kUsage"; }
               run_args+=(--timeout "$2"); shift 2 ;;
    --native|--vm|--verbose) run_args+=("$1"); shift ;;
    -h|--help) usage; exit 0 ;;
    *) usage >&2; exit "$kUsage" ;;
  esac
done

own_out=0
if [[ -z $out_dir ]]; then out_dir=$(mktemp -d "${TMPDIR:-/tmp}/vcan-smoke.XXXXXX"); own_out=1; fi
mkdir -p "$out_dir"
rm -f "$out_dir/dump.log" "$out_dir/checks.txt" "$out_dir/perm-0600.txt"

t0=$(date +%s.%N)
set +e
"$tools_dir/can-run.sh" "${run_args[@]}" --out "$out_dir" -- "$tools_dir/vcan-smoke.sh" --guest
rc=$?
set -e
t1=$(date +%s.%N)
if [[ $rc -eq $kSkip ]]; then exit "$kSkip"; fi

fail=0
check() {  # $1 = description, rest = command that must succeed
  local what=$1; shift
  if "$@"; then echo "$me: ok   $what"; else echo "$me: FAIL $what"; fail=1; fi
}
[[ -f $out_dir/checks.txt ]] && sed 's/^/  /' "$out_dir/checks.txt"
check "run exit status 0 (was $rc)" test "$rc" -eq 0
check "dump.log has the cansend frame" grep -qE ' vcan0 123#DEADBEEF$' "$out_dir/dump.log"
check "guest's 0600 file readable on the host" grep -qx 'written by the guest' "$out_dir/perm-0600.txt"
for c in python_can_rx python_can_timestamp so_timestamp error_frame_rx error_frame_filtered canfd_rx; do
  check "$c" grep -qE "^$c ok" "$out_dir/checks.txt"
done
awk -v t0="$t0" -v t1="$t1" 'BEGIN { printf "vcan-smoke: total %.2f s\n", t1 - t0 }'
if [[ $fail -eq 0 ]]; then
  [[ $own_out -eq 0 ]] || rm -rf "$out_dir"
  echo "vcan-smoke: passed"
  exit 0
fi
echo "vcan-smoke: failed; files kept in $out_dir"
exit 1
