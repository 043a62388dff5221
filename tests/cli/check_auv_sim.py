#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""CLI contract of auv-sim: --json keys and the paper thresholds, --help, and exit status 2
with a one-line error for every kind of bad input.

usage: check_auv_sim.py AUV_SIM SCENARIO_DIR WORKDIR
"""
import json
import os
import subprocess
import sys

KEYS = {"scenario", "controller", "scalar", "max_m", "min_m", "avg_m", "converge_s",
        "window_start_s"}
# Acceptance thresholds (docs/design.md section 6, after the paper's Tables 2 and 3):
# (avg_m, max_m, converge_s) upper bounds.
LIMITS = {"paper-undisturbed": (0.00146, 0.0020, 8.0), "paper-disturbed": (0.00162, 0.0030, 10.0)}

failures = []


def run(args, **kw):
    return subprocess.run([SIM] + args, capture_output=True, text=True, timeout=120, **kw)


def expect(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)
    else:
        print("ok:  ", what)


def main():
    global SIM
    SIM, scen_dir, work = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    out = os.path.join(work, "out")

    for scalar in ("double", "float", "fixed"):
        p = run(["--json", "--no-plots", "--scalar", scalar, "--out", out])
        expect(p.returncode == 0, f"--json --scalar {scalar} exits 0 (got {p.returncode})")
        cases = [json.loads(line) for line in p.stdout.splitlines() if line.strip()]
        expect(len(cases) == 4, f"{scalar}: four JSON objects (got {len(cases)})")
        for c in cases:
            expect(KEYS <= set(c), f"{scalar}: keys {sorted(KEYS - set(c))} present")
            if c["controller"] != "ntsm":
                continue
            avg, mx, conv = LIMITS[c["scenario"]]
            tag = f"{c['scenario']} ntsm {scalar}"
            expect(c["avg_m"] <= avg, f"{tag}: avg_m {c['avg_m']:.6f} <= {avg}")
            expect(c["max_m"] <= mx, f"{tag}: max_m {c['max_m']:.6f} <= {mx}")
            expect(c["converge_s"] is not None and c["converge_s"] <= conv,
                   f"{tag}: converge_s {c['converge_s']} <= {conv}")
        for c in cases:
            csv = os.path.join(out, f"{c['scenario']}_{c['controller']}_{scalar}.csv")
            expect(os.path.getsize(csv) > 1000, f"CSV written: {os.path.basename(csv)}")

    p = run(["--help"])
    expect(p.returncode == 0 and "--scalar" in p.stdout, "--help exits 0 and documents --scalar")

    bad_dir = os.path.join(work, "bad")
    os.makedirs(bad_dir, exist_ok=True)
    good = open(os.path.join(scen_dir, "paper-undisturbed.scn")).read()
    variants = {
        "nonpositive-period": good.replace("control_period_s = 0.05", "control_period_s = 0"),
        "malformed-number": good.replace("duration_s = 100", "duration_s = 1O0"),
        "unknown-key": good + "\nreference.radius = 3\n",
        "no-equals": good + "\nthis line has no equals sign\n",
        "duplicate": good + "\nduration_s = 50\n",
        "negative-window": good.replace("window_start_s = 20", "window_start_s = -1"),
        "not-multiple": good.replace("plant_step_s = 0.001", "plant_step_s = 0.003"),
    }
    for name, text in variants.items():
        path = os.path.join(bad_dir, name + ".scn")
        with open(path, "w") as f:
            f.write(text)
        p = run(["--no-plots", "--out", out, path])
        err = p.stderr.strip().splitlines()
        expect(p.returncode == 2 and len(err) == 1 and err[0].startswith("auv-sim: error:"),
               f"bad scenario '{name}': exit 2 with one error line (got {p.returncode}: {err})")
    for args, what in ((["--bogus"], "unknown flag"), (["--scalar", "half"], "bad scalar"),
                       (["--controller"], "missing value"),
                       ([os.path.join(work, "missing.scn")], "unreadable scenario")):
        p = run(args + ["--no-plots", "--out", out])
        err = p.stderr.strip().splitlines()
        expect(p.returncode == 2 and len(err) == 1, f"{what}: exit 2 with one error line "
               f"(got {p.returncode}: {err})")

    print(f"{len(failures)} failed" if failures else "all checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
