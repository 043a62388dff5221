#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# auv-param over a real SocketCAN interface against param-node (the firmware's ParamServer on
# SocketCAN): list, a set then a get by a second run (the node keeps it), a refusal while armed.
# usage: hil_auv_param.sh PARAM_NODE AUV_PARAM   (the interface: $AUV_VM_IFACE, default vcan0)
set -eu
node=$1
tool=$2
ifc=${AUV_VM_IFACE:-vcan0}
# Outputs go where the run may write (the rest of the VM's file system is read-only).
cd "${AUV_VM_OUT:-.}"
fail() { echo "FAIL: $*"; kill "$pid" 2>/dev/null || true; exit 1; }

"$node" --iface "$ifc" --duration-s 30 > node.log 2>&1 &
pid=$!
sleep 1
n=$("$tool" --iface "$ifc" list | grep -c '^0x') || fail "list"
[ "$n" -gt 0 ] || fail "list printed no parameter"
"$tool" --iface "$ifc" set ntsm.x.j=0.7 controller.coast_max_periods=25 > set.txt || fail "set"
grep -q 'ntsm.x.j = 0.699999988 1/s^2 (in force)' set.txt || fail "set: $(cat set.txt)"
"$tool" --iface "$ifc" get ntsm.x.j controller.coast_max_periods > get.txt || fail "get"
grep -q 'ntsm.x.j = 0.699999988' get.txt || fail "get after set: $(cat get.txt)"
grep -q 'controller.coast_max_periods = 25 periods' get.txt || fail "get after set: $(cat get.txt)"
kill "$pid"
wait "$pid" 2>/dev/null || true

"$node" --iface "$ifc" --duration-s 30 --armed > node-armed.log 2>&1 &
pid=$!
sleep 1
if "$tool" --iface "$ifc" set observer_bandwidth_rad_s=20 2> refused.txt; then fail "armed: accepted"; fi
grep -q 'refused while armed' refused.txt || fail "armed: $(cat refused.txt)"
kill "$pid"
wait "$pid" 2>/dev/null || true
echo "hil auv-param: list ($n parameters), set, get, armed refusal over $ifc"
