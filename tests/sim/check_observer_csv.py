#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""auv-sim's observer columns and summary (docs/usage.md "Observer columns"), on the paper's
disturbed case under each controller:
  - the CSV keeps its first 24 columns (t_s ... thr5_pct, read by tools and tests) and appends,
    per channel x, y, z, theta, psi, z1, z2, z3, sigma, U, w, f with the units in their names;
  - every value is finite, except sigma under LADRC and PID ("nan": they have no sliding
    variable), and sigma is finite under NTSM-ADRDC;
  - w is zero on the undisturbed case and not zero on the disturbed one;
  - the summary's observer table prints, per case and channel, the RMS over t >= 10 s of w, of
    z3 - w and of z3 - (f + w) that the CSV gives (to the printed 5 decimals).
A run takes a fraction of a second; no figures are drawn.

usage: check_observer_csv.py AUV_SIM SCENARIO_DIR WORK_DIR
"""
import csv
import math
import os
import shutil
import subprocess
import sys

LEGACY = ("t_s,x_m,y_m,z_m,theta_rad,psi_rad,xd_m,yd_m,zd_m,thetad_rad,psid_rad,"
          "tau_u_N,tau_v_N,tau_w_N,tau_q_Nm,tau_r_Nm,E_m,status").split(",") + \
         [f"thr{i}_pct" for i in range(6)]
CHANNELS = [("x", "m"), ("y", "m"), ("z", "m"), ("theta", "rad"), ("psi", "rad")]
# The summary's window start: auv-sim's kObserverFiguresFromS (sim_host/include/auv/sim/run.hpp).
FROM_S = 10.0


def columns(c, u):
    return [f"z1_{c}_{u}", f"z2_{c}_{u}_s", f"z3_{c}_{u}_s2", f"sigma_{c}_{u}", f"U_{c}_{u}_s2",
            f"w_{c}_{u}_s2", f"f_{c}_{u}_s2"]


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
        else:
            print("ok  ", what)

    expected_head = LEGACY + [k for c, u in CHANNELS for k in columns(c, u)]
    for scn in ("paper-disturbed", "paper-undisturbed"):
        for law in ("ntsm", "ladrc", "pid"):
            p = subprocess.run([sim, "--no-plots", "--controller", law, "--out", work,
                                os.path.join(scen_dir, scn + ".scn")],
                               capture_output=True, text=True, timeout=300)
            expect(p.returncode == 0, f"{scn} {law}: exit 0 (got {p.returncode}: {p.stderr.strip()})")
            if p.returncode != 0:
                continue
            with open(os.path.join(work, f"{scn}_{law}_double.csv"), newline="") as f:
                rows = list(csv.reader(f))
            head, body = rows[0], rows[1:]
            expect(head == expected_head, f"{scn} {law}: header is the legacy 24 columns then the "
                   f"observer columns (got {head[24:]})")
            if head != expected_head:
                continue
            col = {k: [float(r[i]) for r in body] for i, k in enumerate(head)}
            for c, u in CHANNELS:
                names = columns(c, u)
                sigma = names[3]
                finite = all(math.isfinite(v) for k in names if k != sigma for v in col[k])
                expect(finite, f"{scn} {law} {c}: z1, z2, z3, U, w, f finite in every row")
                if law == "ntsm":
                    expect(all(math.isfinite(v) for v in col[sigma]), f"{scn} {law} {c}: sigma finite")
                else:
                    expect(all(math.isnan(v) for v in col[sigma]), f"{scn} {law} {c}: sigma is nan")
                w = col[names[5]]
                if scn == "paper-disturbed":
                    expect(max(abs(v) for v in w) > 1e-3, f"{scn} {law} {c}: w is not zero")
                else:
                    expect(all(v == 0.0 for v in w), f"{scn} {law} {c}: w is zero without disturbance")
            # The summary's figures against the CSV's.
            sel = [i for i, t in enumerate(col["t_s"]) if t >= FROM_S]
            table = p.stdout.splitlines()
            start = [i for i, l in enumerate(table) if l.startswith("observers:")]
            expect(len(start) == 1, f"{scn} {law}: the summary has an observer table")
            if len(start) != 1:
                continue
            lines = table[start[0]:start[0] + 6]

            def rms(vals):
                return math.sqrt(sum(v * v for v in vals) / len(vals))
            want = {"w": [], "z3 - w": [], "z3 - (f + w)": []}
            for c, u in CHANNELS:
                z3, w, ff = (col[f"z3_{c}_{u}_s2"], col[f"w_{c}_{u}_s2"], col[f"f_{c}_{u}_s2"])
                want["w"].append(rms([w[i] for i in sel]))
                want["z3 - w"].append(rms([z3[i] - w[i] for i in sel]))
                want["z3 - (f + w)"].append(rms([z3[i] - ff[i] for i in sel]))
            for label, vals in want.items():
                got = [l for l in lines[3:] if l[37:50].strip() == label]
                expect(len(got) == 1, f"{scn} {law}: the table has a '{label}' line")
                if len(got) == 1:
                    printed = [float(v) for v in got[0][50:].split()]
                    expect(len(printed) == 5 and all(abs(a - b) <= 6e-6 for a, b in zip(printed, vals)),
                           f"{scn} {law}: '{label}' = the CSV's RMS {['%.5f' % v for v in vals]} "
                           f"(printed {printed})")

    print(f"{len(failures)} failed" if failures else "all checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
