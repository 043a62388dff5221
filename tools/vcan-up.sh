#!/usr/bin/env bash
# Brings up SocketCAN vcan interfaces on a host whose kernel has vcan. Idempotent.
# SPDX-License-Identifier: Apache-2.0
set -euo pipefail

readonly kCannot=2
me=vcan-up

usage() {
  cat <<'EOF'
usage: tools/vcan-up.sh [--check] [IFACE...]

Makes each IFACE (default vcan0) exist as a vcan interface and be up: loads the vcan module if
needed (modprobe vcan), then 'ip link add dev IFACE type vcan' and 'ip link set up IFACE'.
Anything already in place is left as it is, so running it twice is harmless. Needs root for
changes (uses 'sudo -n' when not root and sudo is there).

  --check     change nothing; exit 0 if every IFACE is already an up vcan, 2 otherwise
  -h, --help  this text

exit status: 0 when every IFACE is up; 2 with one line saying why when that cannot be done
(no vcan in this kernel, no permission, a non-vcan interface of that name, no 'ip').
EOF
}

cannot() { echo "$me: $*" >&2; exit "$kCannot"; }

check_only=0
ifaces=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    -h|--help) usage; exit 0 ;;
    --check) check_only=1; shift ;;
    -*) usage >&2; cannot "unknown option '$1'" ;;
    *) ifaces+=("$1"); shift ;;
  esac
done
[[ ${#ifaces[@]} -gt 0 ]] || ifaces=(vcan0)

command -v ip >/dev/null || cannot "'ip' not found (apt-get install iproute2)"

as_root=()
if [[ $(id -u) -ne 0 ]]; then
  if command -v sudo >/dev/null; then as_root=(sudo -n); fi
fi
# Runs a command as root; its stderr is kept for the one-line reason.
privileged() { "${as_root[@]}" "$@" 2>"$err_file"; }
err_file=$(mktemp)
trap 'rm -f "$err_file"' EXIT
reason() { tr '\n' ' ' <"$err_file" | sed 's/ *$//'; }

is_vcan() { ip -details link show dev "$1" 2>/dev/null | grep -qE '^[[:space:]]+vcan( |$)'; }
is_up() { ip link show dev "$1" 2>/dev/null | head -n 1 | grep -qE '[<,]UP[,>]'; }

for i in "${ifaces[@]}"; do
  [[ $i =~ ^[A-Za-z0-9_.-]{1,15}$ ]] || cannot "bad interface name '$i'"
  if ip link show dev "$i" >/dev/null 2>&1; then
    is_vcan "$i" || cannot "$i exists but is not a vcan interface"
    if is_up "$i"; then continue; fi
    [[ $check_only -eq 0 ]] || cannot "$i exists but is down"
    privileged ip link set up "$i" || cannot "cannot set $i up: $(reason)"
    continue
  fi
  [[ $check_only -eq 0 ]] || cannot "$i does not exist"
  if [[ ! -d /sys/module/vcan ]]; then
    if command -v modprobe >/dev/null; then
      privileged modprobe vcan || true
    fi
  fi
  if ! privileged ip link add dev "$i" type vcan; then
    if grep -qi 'unknown device type' "$err_file"; then
      cannot "this kernel ($(uname -r)) has no vcan support: $(reason) (tools/vcan-vm.sh runs CAN tests in a VM)"
    fi
    if grep -qi 'not permitted' "$err_file"; then
      cannot "no permission to create $i (needs root or CAP_NET_ADMIN): $(reason)"
    fi
    cannot "cannot create $i: $(reason)"
  fi
  privileged ip link set up "$i" || cannot "cannot set $i up: $(reason)"
done
echo "$me: ${ifaces[*]} up"
