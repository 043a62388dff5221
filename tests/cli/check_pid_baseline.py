#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""The PID baseline flies the paper's two cases through auv-sim in every scalar: the run is ok,
its errors are finite, it converges within 40 s (measured: about 25 s), its average error in the window is
within 3 cm (measured: 1.8 and 2.0 cm in double), the scalars agree to 2 mm, and it stays behind
NTSM-ADRDC (the paper's claim against a tuned cascade, not only against its LADRC).

  check_pid_baseline.py AUV_SIM SCENARIO_DIR WORKDIR
"""
import json
import subprocess
import sys
from pathlib import Path


def run(sim, scn, law, scalar, work):
    r = subprocess.run([sim, "--controller", law, "--scalar", scalar, "--json", "--no-plots", "--out", str(work), scn],
                       capture_output=True, text=True, timeout=600)
    if r.returncode != 0:
        raise RuntimeError(f"auv-sim {law} {scalar} {scn}: exit {r.returncode}: {r.stderr[-300:]}")
    return json.loads(r.stdout.strip().splitlines()[-1])


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    sim, scn_dir, work = argv[0], Path(argv[1]), Path(argv[2])
    work.mkdir(parents=True, exist_ok=True)
    fails = []
    for case in ("paper-undisturbed", "paper-disturbed"):
        scn = str(scn_dir / f"{case}.scn")
        avg = {}
        for scalar in ("double", "float", "fixed"):
            j = run(sim, scn, "pid", scalar, work)
            print(f"{case} pid {scalar}: avg {j['avg_m']} m, max {j['max_m']} m, converges {j['converge_s']} s")
            if j["status"] != "ok" or j["avg_m"] is None or not (j["avg_m"] < 0.03):
                fails.append(f"{case} {scalar}: {j}")
            if j["converge_s"] is None or j["converge_s"] > 40.0:
                fails.append(f"{case} {scalar}: converges at {j['converge_s']} s, not within 40 s")
            avg[scalar] = j["avg_m"] or 1e9
        if abs(avg["float"] - avg["double"]) > 2e-3 or abs(avg["fixed"] - avg["double"]) > 2e-3:
            fails.append(f"{case}: scalars disagree {avg}")
        ntsm = run(sim, scn, "ntsm", "double", work)
        if not ntsm["avg_m"] < avg["double"]:
            fails.append(f"{case}: NTSM-ADRDC {ntsm['avg_m']} not below PID {avg['double']}")
    for f in fails:
        print("FAIL:", f)
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
