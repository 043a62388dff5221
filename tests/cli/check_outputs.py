#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""What auv-sim writes and how it fails on outputs: the terminal footer and the figures are
labelled with the scenario's own metrics window and threshold, the CSV ends with one command
column per thruster in %, two scenarios with one name are refused (exit 2, one line) instead of
overwriting each other, and an output folder that cannot be made is exit 1 (as --help says).

usage: check_outputs.py AUV_SIM SCENARIO_DIR WORK_DIR
"""
import csv
import os
import shutil
import subprocess
import sys


def main():
    if len(sys.argv) == 2 and sys.argv[1] in ("-h", "--help"):
        print(__doc__)
        return 0
    if len(sys.argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    sim, scen_dir, work = sys.argv[1:]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    failures = []

    def expect(cond, what):
        if not cond:
            failures.append(what)
            print("FAIL:", what)

    def run(args):
        return subprocess.run([sim] + args, capture_output=True, text=True, timeout=300)

    base = open(os.path.join(scen_dir, "paper-undisturbed.scn")).read()
    own = os.path.join(work, "own.scn")
    with open(own, "w") as f:
        f.write("".join(l for l in base.splitlines(keepends=True)
                        if not l.startswith(("name", "metrics.")))
                + "name = own-window\nmetrics.window_start_s = 40\n"
                "metrics.converge_threshold_m = 0.01\n")
    out = os.path.join(work, "out")
    p = run(["--controller", "ntsm", "--out", out, own])
    expect(p.returncode == 0, f"own scenario: exit 0 (got {p.returncode}: {p.stderr.strip()})")
    footer = [l for l in p.stdout.splitlines() if l.startswith("metrics:")]
    expect(len(footer) == 1 and "own-window 40 s" in footer[0] and "own-window 0.01 m" in footer[0]
           and "20 s" not in footer[0] and "0.05" not in footer[0],
           f"footer names the scenario's window and threshold: {footer}")
    for kind in ("3d", "xyz", "att", "errors", "E", "tau", "thr", "z3"):
        png = os.path.join(out, f"own-window_double_{kind}.png")
        expect(os.path.isfile(png) and os.path.getsize(png) > 1000, f"figure {png} written")

    with open(os.path.join(out, "own-window_ntsm_double.csv"), newline="") as f:
        rows = list(csv.reader(f))
    head = rows[0]
    thr = [f"thr{i}_pct" for i in range(6)]
    expect(head[:18][-2:] == ["E_m", "status"] and head[18:24] == thr,
           f"CSV columns E_m, status, then {thr} (got {head})")
    cmds = [float(v) for r in rows[1:] for v in r[18:24]]
    expect(len(cmds) == 6 * (len(rows) - 1) and all(-100 <= v < 100 for v in cmds)
           and any(abs(v) > 1 for v in cmds), "thruster commands in % within [-100, 100)")

    twin = os.path.join(work, "twin.scn")
    shutil.copy(own, twin)
    p = run(["--no-plots", "--out", out, own, twin])
    err = p.stderr.strip().splitlines()
    expect(p.returncode == 2 and len(err) == 1 and "own-window" in err[0],
           f"two scenarios with one name: exit 2 with one line (got {p.returncode}: {err})")

    p = run(["--no-plots", "--out", "/proc/auv-sim-cannot-write-here", own])
    err = p.stderr.strip().splitlines()
    expect(p.returncode == 1 and len(err) == 1 and "cannot create" in err[0],
           f"--out in /proc: exit 1 with one line (got {p.returncode}: {err})")

    print(f"{len(failures)} failed" if failures else "all checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
