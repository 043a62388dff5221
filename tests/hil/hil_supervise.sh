#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# A supervisor written from the DBC alone (tools/auv-supervise, python-can + canmatrix) over a
# real vcan: auv-ctl and auv-plant in realtime, the plant not supervising (supervisor.arm = 0,
# no SupCmd at all). Checks: an arm before any mission refused (MissionInvalid); the mission
# tests/hil/supervise-mission.txt uploaded (MisData from the DBC, MisAck Accepted) and started;
# no thruster frame before the arm; thrust while armed; disarm answered and zero commands after
# it; stop latched, a later arm refused with reason Stopped.
# Runs inside tools/can-run.sh: AUV_VM_IFACE, AUV_VM_OUT. Usage: hil_supervise.sh BUILD_DIR SRC_DIR
B=$1/sim_host
S=$2
out=$AUV_VM_OUT
# The test is about arming, not freshness. The disarmed vehicle rests in a noise-free plant, so
# consecutive samples can be identical to the last bit, which the stuck-source rule takes for a
# frozen sensor (docs/protocol.md, Freshness): off here, as in peer-north.scn. A 1 s sensor
# timeout and a 0.5 s latency bound let a VM that a loaded host pauses keep flying.
printf 'name = sup\nduration_s = 60\nsupervisor.arm = 0\nsupervisor.heartbeat_end_s = 0\ncontroller.reject_frozen_data = 0\ncontroller.sensor_timeout_periods = 20\ncontroller.max_latency_periods = 10\n' > "$out/sup.scn"
"$B/hil/auv-ctl" --can "$AUV_VM_IFACE" --mode realtime --scenario "$out/sup.scn" --duration 62 --quiet &
ctl=$!
"$B/auv-plant" --can "$AUV_VM_IFACE" --mode realtime --scenario "$out/sup.scn" --out "$out" > "$out/plant.txt" 2>&1 &
plant=$!
sleep 1
/usr/bin/python3 "$S/tools/auv-supervise" --iface "$AUV_VM_IFACE" --answer-timeout 5 --json \
  wait:1 arm "mission:$S/tests/hil/supervise-mission.txt" arm wait:2 disarm wait:1 stop wait:1 arm \
  > "$out/sup.txt" 2> "$out/sup.err"
kill $ctl $plant 2>/dev/null
wait 2>/dev/null
cat "$out/sup.txt" "$out/sup.err"
/usr/bin/python3 - "$out/sup.txt" <<'PY'
import json, sys
steps = [json.loads(l) for l in open(sys.argv[1]) if l.strip()]
want = [("wait", lambda s: s["frames"] == 0),
        ("arm", lambda s: not s["accepted"] and s["refusal"] == "MissionInvalid"),
        ("mission", lambda s: s["accepted"] and s["status"] == "Started"),
        ("arm", lambda s: s["accepted"] and s["state"] == "Armed"),
        ("wait", lambda s: s["frames"] > 0 and s["thrust_max_pct"] > 1.0),
        ("disarm", lambda s: s["accepted"] and s["state"] == "Disarmed"),
        ("wait", lambda s: s["frames"] > 0 and s["thrust_max_pct"] == 0.0),
        ("stop", lambda s: s["accepted"] and s["state"] == "Stopped"),
        ("wait", lambda s: s["thrust_max_pct"] == 0.0),
        ("arm", lambda s: not s["accepted"] and s["refusal"] == "Stopped")]
ok = len(steps) == len(want)
for i, (name, test) in enumerate(want):
    good = i < len(steps) and steps[i]["step"].startswith(name) and test(steps[i])
    print(("ok  " if good else "FAIL"), name, steps[i] if i < len(steps) else "missing")
    ok = ok and good
sys.exit(0 if ok else 1)
PY
