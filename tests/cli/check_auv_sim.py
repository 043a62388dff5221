#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""CLI contract of auv-sim: --json keys and the paper thresholds, --help, exit status 2 with a
one-line error naming the key for every kind of bad input (values the chosen --scalar cannot
hold, periods out of range, bounds at their edges, a directory or a device as the scenario),
exit status 1 with a "status" and null figures for a diverged plant, and never NaN or infinity
in the JSON.

usage: check_auv_sim.py AUV_SIM SCENARIO_DIR WORKDIR
"""
import json
import os
import subprocess
import sys

KEYS = {"scenario", "controller", "scalar", "status", "max_m", "min_m", "avg_m", "converge_s",
        "window_start_s"}
# Acceptance thresholds (docs/design.md section 6, after the paper's Tables 2 and 3):
# (avg_m, max_m, converge_s) upper bounds.
LIMITS = {"paper-undisturbed": (0.00146, 0.0020, 8.0), "paper-disturbed": (0.00162, 0.0030, 10.0)}

failures = []


def run(args, timeout=120, **kw):
    try:
        return subprocess.run([SIM] + args, capture_output=True, text=True, timeout=timeout, **kw)
    except subprocess.TimeoutExpired:
        return subprocess.CompletedProcess(args, -999, "", f"(hung: killed after {timeout} s)")


def reject_constant(c):
    raise ValueError(f"non-JSON number {c}")


def parse_json_lines(stdout):
    """The JSON objects of stdout; NaN/Infinity (not JSON) raise."""
    return [json.loads(line, parse_constant=reject_constant)
            for line in stdout.splitlines() if line.strip()]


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
        cases = parse_json_lines(p.stdout)
        expect(len(cases) == 4, f"{scalar}: four JSON objects (got {len(cases)})")
        for c in cases:
            expect(KEYS <= set(c), f"{scalar}: keys {sorted(KEYS - set(c))} present")
            expect(c.get("status") == "ok", f"{scalar}: status ok (got {c.get('status')})")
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
    # Values the controller's scalar cannot hold, simulator limits, and bounds at their edges:
    # (scenario lines, --scalar, text the one error line must contain).
    edits = [
        ("thrusters.max_force_n = 1e9", "fixed", "thrusters.max_force_n"),
        ("thrusters.max_force_n = 1e-6", "fixed", "thrusters.max_force_n"),
        ("control_period_s = 0.002", "fixed", "control_period_s"),
        ("control_period_s = 4e-13\nplant_step_s = 4e-13", "double", "control_period_s"),
        ("control_period_s = 4000\nplant_step_s = 1", "double", "control_period_s"),
        ("plant_step_s = 0.000005", "double", "plant_step_s"),
        ("duration_s = 1e6", "double", "duration_s"),
        ("reference.pitch_rad = 1.4", "double", "reference.pitch_rad"),
        ("initial.theta_rad = -1.4", "double", "initial.theta_rad"),
        ("controller.sensor_timeout_periods = 0", "double", "controller.sensor_timeout_periods"),
        ("controller.sensor_timeout_periods = 2", "double", "controller.max_latency_periods"),
        ("controller.sensor_timeout_periods = 1\ncontroller.max_latency_periods = 0", "double",
         "controller.sensor_timeout_periods"),
        ("controller.restart_confirm_samples = 1", "double", "controller.restart_confirm_samples"),
        ("ntsm.x.lambda = 2", "double", "ntsm.x.lambda"),
        ("ntsm.y.lambda = 1", "double", "ntsm.y.lambda"),
        ("ntsm.y.lambda = 1.999999", "fixed", "ntsm.y.lambda"),
        ("thrusters.max_force_n = 1e39", "float", "thrusters.max_force_n"),
    ]
    base = "\n".join(l for l in good.splitlines()
                     if not l.startswith(("control_period_s", "plant_step_s", "duration_s")))
    for i, (lines, scalar, key) in enumerate(edits):
        path = os.path.join(bad_dir, f"edit{i}.scn")
        keys = {l.split("=")[0].strip() for l in lines.split("\n")}
        text = "\n".join(l for l in base.splitlines() if l.split("=")[0].strip() not in keys)
        with open(path, "w") as f:
            f.write(text + "\n" + lines + "\n")
        p = run(["--no-plots", "--json", "--scalar", scalar, "--out", out, path])
        err = p.stderr.strip().splitlines()
        expect(p.returncode == 2 and len(err) == 1 and key in err[0] and p.stdout == "",
               f"'{lines.replace(chr(10), '; ')}' with --scalar {scalar}: exit 2, one error line naming {key} "
               f"(got {p.returncode}: {err})")
    # The same bounds just inside are accepted (short runs).
    for lines, scalar in (("control_period_s = 0.004\nduration_s = 2", "fixed"),
                          ("thrusters.max_force_n = 16000\nduration_s = 2", "fixed"),
                          ("ntsm.x.lambda = 1.999\nduration_s = 2", "fixed"),
                          ("reference.pitch_rad = 1.396\nduration_s = 2", "double"),
                          ("controller.sensor_timeout_periods = 2\ncontroller.max_latency_periods = 0\nduration_s = 2", "double")):
        path = os.path.join(bad_dir, "inside.scn")
        keys = {l.split("=")[0].strip() for l in lines.split("\n")}
        text = "\n".join(l for l in good.splitlines() if l.split("=")[0].strip() not in keys)
        with open(path, "w") as f:
            f.write(text + "\n" + lines + "\n")
        p = run(["--no-plots", "--json", "--controller", "ntsm", "--scalar", scalar, "--out", out, path])
        expect(p.returncode == 0, f"'{lines.replace(chr(10), '; ')}' with --scalar {scalar} is accepted (got {p.returncode}: "
               f"{p.stderr.strip()[-200:]})")

    # A plant that diverges: exit 1, status "diverged", null figures, no NaN in the JSON.
    path = os.path.join(bad_dir, "diverge.scn")
    with open(path, "w") as f:
        f.write("name = diverge\nduration_s = 2\nmetrics.window_start_s = 0\ninitial.u_m_s = 1e150\n")
    p = run(["--no-plots", "--json", "--controller", "ntsm", "--out", out, path])
    try:
        cases = parse_json_lines(p.stdout)
    except ValueError as e:
        cases = []
        expect(False, f"diverged run: JSON is valid ({e}: {p.stdout[:200]})")
    expect(p.returncode == 1 and len(cases) == 1 and cases[0]["status"] == "diverged"
           and cases[0]["avg_m"] is None and "diverged" in p.stderr,
           f"diverged plant: exit 1, status diverged, avg_m null (got {p.returncode}: {p.stdout[:200]})")

    # Inputs that are not regular files: one error line, exit 2, no hang.
    fifo = os.path.join(work, "fifo.scn")
    if not os.path.exists(fifo):
        os.mkfifo(fifo)
    for path in (work, "/dev/zero", "/dev/null", fifo):
        p = run(["--no-plots", "--out", out, path], timeout=20)
        err = p.stderr.strip().splitlines()
        expect(p.returncode == 2 and len(err) == 1 and "regular file" in err[0],
               f"scenario '{path}': exit 2 with one error line (got {p.returncode}: {err})")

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
