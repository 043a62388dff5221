#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Fault cases over SocketCAN: auv-ctl and auv-plant in lockstep on a vcan (tools/can-run.sh:
native vcan0, else the throwaway VM), the faults injected by auv-plant, against auv-sim in-process.

usage: check_faults_hil.py --src REPO --build DIR --out DIR [--timeout S] SCENARIO...

The cases must be ones whose faults leave a complete sample in every period (docs/faults.md
"auv-plant"): then the plant's JSON line equals auv-sim's field for field (max_ref_shift_periods
is in-process only: null over the bus) and the CSVs are identical.
exit status: 0 identical, 1 a difference or a failed run, 2 bad usage, 77 no CAN possible here.
"""
import argparse
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import hil_compare  # noqa: E402  (tools/hil_compare.py: the CSV rule of every lockstep check)

IN_PROCESS_ONLY = {"max_ref_shift_periods"}


def json_lines(path):
    out = {}
    with open(path, encoding="utf-8") as f:
        for line in f:
            if line.startswith("{"):
                j = json.loads(line)
                out[j["scenario"]] = j
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--src", required=True)
    ap.add_argument("--build", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--timeout", type=int, default=540)
    ap.add_argument("scenarios", nargs="+")
    a = ap.parse_args()
    inproc, hil = os.path.join(a.out, "inproc"), os.path.join(a.out, "hil")
    for d in (inproc, hil):
        os.makedirs(d, exist_ok=True)
        for n in os.listdir(d):
            os.remove(os.path.join(d, n))
    sim = os.path.join(a.build, "sim_host", "auv-sim")
    r = subprocess.run([sim, "--json", "--no-plots", "--controller", "ntsm", "--out", inproc] + a.scenarios,
                       capture_output=True, text=True)
    if r.returncode != 0:
        print("check_faults_hil: auv-sim failed: " + r.stderr)
        return 1
    ref = {}
    for line in r.stdout.splitlines():
        if line.startswith("{"):
            j = json.loads(line)
            ref[j["scenario"]] = j
    rc = subprocess.run([os.path.join(a.src, "tools", "can-run.sh"), "--timeout", str(a.timeout), "--out", hil, "--",
                         os.path.join(a.src, "tools", "hil-run.sh"), "--build", a.build, "--controller", "ntsm",
                         "--mode", "lockstep"] + a.scenarios).returncode
    if rc == 77:
        return 77
    ok = rc == 0
    if not ok:
        print("FAIL the HIL run exited %d (see %s/exit-codes.txt)" % (rc, hil))
    got = json_lines(os.path.join(hil, "results.json")) if os.path.exists(os.path.join(hil, "results.json")) else {}
    for name, j in sorted(ref.items()):
        h = got.get(name)
        if h is None:
            print("FAIL %s: no JSON line from auv-plant" % name)
            ok = False
            continue
        diff = {k: (j[k], h.get(k)) for k in j if k not in IN_PROCESS_ONLY and j[k] != h.get(k)}
        diff.update({k: (None, h[k]) for k in h if k not in j})
        stray = {k: h.get(k) for k in IN_PROCESS_ONLY if h.get(k) is not None}
        csv = "%s_ntsm_double.csv" % name
        # Byte for byte but the controller's observer columns, which auv-plant cannot see.
        same_csv = hil_compare.same_plant_csv(os.path.join(inproc, csv), os.path.join(hil, csv))
        passed = not diff and not stray and same_csv
        ok = ok and passed
        print("%s %s over vcan: JSON %s, CSV %s" % ("PASS" if passed else "FAIL", name,
              "identical" if not diff and not stray else "differs: %s %s" % (diff, stray),
              "identical" if same_csv else "differs"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
