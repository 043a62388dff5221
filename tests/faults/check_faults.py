#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Runs the fault catalogue (sim_host/scenarios/faults/*.scn) through auv-sim and asserts each
case's expect.* keys against its --json line (docs/faults.md "Expectations").

usage: check_faults.py --auv-sim PATH --scalar double|float|fixed --work DIR [--table]
                       [--no-fail] [--auv-replay PATH [--paper SCN]] SCENARIO_DIR_OR_FILE...

Per case: auv-sim --json --no-plots --controller ntsm --scalar S --out DIR FILE, one line per
case (PASS / FAIL and the figures). Also checks, once per call, that the JSON holds no nan or
inf, that a case with a fault.seed runs bit for bit the same twice (CSV and JSON), and that a bad
fault key is refused with one error line naming it and exit status 2.

With --auv-replay, every case is also run with --log and its log replayed by auv-replay with the
same scenario (--expect-commands: the faults act the same there, bit for bit); with --paper (the
fault-free scenario) the first case's log must NOT replay identically without its faults.

--table prints the catalogue as a Markdown table (docs/faults.md) after the cases; --no-fail exits
0 even when expect.* keys fail (to measure "before" figures; the other checks still count).
exit status: 0 every expectation holds, 1 one does not (or a run failed), 2 bad usage.
"""
import argparse
import json
import os
import subprocess
import sys

LATE_SAMPLE_BIT = 1 << 13   # CtrlStatus fault bit kLateSample
STALE_SAMPLE_BIT = 1 << 12  # CtrlStatus fault bit kStaleSample


def _le(v, limit):
    return v is not None and v <= limit


# expect.<name>: (what it asserts, check(json, value) -> bool). Names must match
# sim_host/src/fault_keys.cpp kExpectations.
EXPECTATIONS = {
    "max_e_after_fault_m": ("E after the fault start <= {v} m", lambda j, v: _le(j["max_e_after_fault_m"], v)),
    "recovery_peak_ratio_max": ("recovery peak <= {v}x steady", lambda j, v: _le(j["recovery_peak_ratio"], v)),
    "never_running_during_freeze": ("never Running during the freeze",
                                    lambda j, v: v == 0 or j["running_during_freeze"] == 0),
    "late_flagged": ("late-sample flag (bit 13) seen",
                     lambda j, v: v == 0 or (int(j["status_fault_bits"]) & LATE_SAMPLE_BIT) != 0),
    "stale_flagged": ("stale-sample flag (bit 12) seen",
                      lambda j, v: v == 0 or (int(j["status_fault_bits"]) & STALE_SAMPLE_BIT) != 0),
    "max_ref_shift_periods": ("reference moves <= {v} period(s)", lambda j, v: _le(j["max_ref_shift_periods"], v)),
    "frozen_acted_on_max": ("frozen samples acted on <= {v:g} periods", lambda j, v: _le(j["frozen_acted_on"], v)),
}


def read_case(path):
    """(description from the first comment line, {expect name: value}, has seed)."""
    desc, expect, seeded = "", {}, False
    with open(path, encoding="utf-8") as f:
        for line in f:
            s = line.strip()
            if s.startswith("# Fault catalogue") and not desc:
                desc = s.split(":", 1)[1].strip() if ":" in s else ""
            s = s.split("#", 1)[0].strip()
            if "=" not in s:
                continue
            key, val = (x.strip() for x in s.split("=", 1))
            if key.startswith("expect."):
                expect[key[len("expect."):]] = float(val)
            if key == "fault.seed":
                seeded = True
    return desc, expect, seeded


def no_nonfinite(text):
    def refuse(c):
        raise ValueError("non-finite number %s in JSON" % c)
    return json.loads(text, parse_constant=refuse)


def run_case(auv_sim, scalar, work, path, log=False):
    r = subprocess.run([auv_sim, "--json", "--no-plots", "--controller", "ntsm", "--scalar", scalar,
                        "--out", work] + (["--log", work] if log else []) + [path],
                       capture_output=True, text=True, timeout=240)
    if r.returncode != 0:
        raise RuntimeError("%s: auv-sim exit %d: %s" % (path, r.returncode, r.stderr.strip()))
    lines = [l for l in r.stdout.splitlines() if l.startswith("{")]
    if len(lines) != 1:
        raise RuntimeError("%s: expected one JSON line, got %d" % (path, len(lines)))
    return lines[0], no_nonfinite(lines[0])


def csv_of(work, j):
    with open(os.path.join(work, "%s_ntsm_%s.csv" % (j["scenario"], j["scalar"])), "rb") as f:
        return f.read()


def fmt(v, f="%.4g"):
    return "null" if v is None else f % v


def check_replay(auv_replay, scalar, work, j, scenario, want_identical):
    log = os.path.join(work, "%s_ntsm_%s.log" % (j["scenario"], scalar))
    r = subprocess.run([auv_replay, "--log", log, "--scalar", scalar, "--scenario", scenario, "--expect-commands"],
                       capture_output=True, text=True, timeout=240)
    ok = r.returncode == (0 if want_identical else 1)
    what = "replays identically with its faults" if want_identical else "differs when replayed without its faults"
    print("%s %s: the log %s (auv-replay exit %d)" % ("PASS" if ok else "FAIL", j["scenario"], what, r.returncode))
    if not ok:
        print(r.stdout + r.stderr)
    return ok


def check_bad_key(auv_sim, work):
    bad = os.path.join(work, "bad-fault-key.scn")
    with open(bad, "w", encoding="utf-8") as f:
        f.write("name = bad\nfault.1.kind = drop\nfault.1.periods = 3\n")
    r = subprocess.run([auv_sim, "--json", "--no-plots", "--out", work, bad], capture_output=True, text=True,
                       timeout=60)
    lines = r.stderr.strip().splitlines()
    ok = r.returncode == 2 and len(lines) == 1 and "bad-fault-key.scn:2" in lines[0] and "fault.1.periods" in lines[0]
    print("%s bad fault key refused: exit %d, %r" % ("PASS" if ok else "FAIL", r.returncode, r.stderr.strip()))
    return ok


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--auv-sim", required=True)
    ap.add_argument("--scalar", required=True, choices=["double", "float", "fixed"])
    ap.add_argument("--work", required=True, help="output folder for the runs' CSV")
    ap.add_argument("--table", action="store_true", help="print the catalogue as a Markdown table")
    ap.add_argument("--no-fail", action="store_true", help="exit 0 even if expectations fail")
    ap.add_argument("--auv-replay", help="also replay each case's log with auv-replay")
    ap.add_argument("--paper", help="the fault-free scenario, for the negative replay check")
    ap.add_argument("paths", nargs="+", help="scenario files or folders of *.scn")
    a = ap.parse_args()
    files = []
    for p in a.paths:
        if os.path.isdir(p):
            files += sorted(os.path.join(p, n) for n in os.listdir(p) if n.endswith(".scn"))
        else:
            files.append(p)
    if not files:
        print("check_faults: no scenario files in %s" % " ".join(a.paths), file=sys.stderr)
        return 2
    os.makedirs(a.work, exist_ok=True)

    ok = check_bad_key(a.auv_sim, a.work)
    rows = []
    repeat_done = False
    expect_ok = True
    for path in files:
        desc, expect, seeded = read_case(path)
        try:
            text, j = run_case(a.auv_sim, a.scalar, a.work, path, log=bool(a.auv_replay))
        except (RuntimeError, ValueError, subprocess.TimeoutExpired) as e:
            print("FAIL %s" % e)
            ok = False
            continue
        if not expect:
            print("FAIL %s: no expect.* key (a catalogue case must assert something)" % path)
            ok = False
        if a.auv_replay:
            ok = check_replay(a.auv_replay, a.scalar, a.work, j, path, True) and ok
            if a.paper and not rows:
                ok = check_replay(a.auv_replay, a.scalar, a.work, j, a.paper, False) and ok
        if seeded and not repeat_done:
            first_csv = csv_of(a.work, j)
            text2, j2 = run_case(a.auv_sim, a.scalar, a.work, path)
            same = text2 == text and csv_of(a.work, j2) == first_csv
            print("%s %s: two runs with the same seed are identical (JSON and CSV)" %
                  ("PASS" if same else "FAIL", j["scenario"]))
            ok = ok and same
            repeat_done = True
        failed = []
        for name, v in sorted(expect.items()):
            what, check = EXPECTATIONS[name]
            if not check(j, v):
                failed.append(what.format(v=v))
        expect_ok = expect_ok and not failed
        figures = ("max E after fault %s m, recovery peak %s / steady %s = ratio %s, failsafe entries %s, "
                   "fault bits 0x%x, ref shift %s, frozen acted on %s, running in freeze %s" %
                   (fmt(j["max_e_after_fault_m"]), fmt(j["recovery_peak_cmd_raw"], "%g"),
                    fmt(j["steady_peak_cmd_raw"], "%g"), fmt(j["recovery_peak_ratio"], "%.3g"),
                    fmt(j["failsafe_entries"], "%g"), int(j["status_fault_bits"]),
                    fmt(j["max_ref_shift_periods"], "%g"), fmt(j["frozen_acted_on"], "%g"),
                    fmt(j["running_during_freeze"], "%g")))
        print("%s %s [%s]: %s%s" % ("FAIL" if failed else "PASS", j["scenario"], a.scalar, figures,
                                    ("; expected: " + "; ".join(failed)) if failed else ""))
        rows.append((os.path.basename(path)[:-4], desc,
                     "; ".join(EXPECTATIONS[n][0].format(v=v) for n, v in sorted(expect.items())), j, not failed))
    if a.table:
        print("\n| case | injects | expected | max E after fault (m) | recovery peak / steady (raw) | ratio | "
              "%s today |" % a.scalar)
        print("|---|---|---|---|---|---|---|")
        for name, desc, exp, j, passed in rows:
            print("| `%s` | %s | %s | %s | %s / %s | %s | %s |" % (
                name, desc, exp, fmt(j["max_e_after_fault_m"]), fmt(j["recovery_peak_cmd_raw"], "%g"),
                fmt(j["steady_peak_cmd_raw"], "%g"), fmt(j["recovery_peak_ratio"], "%.3g"),
                "pass" if passed else "**fail**"))
    print("check_faults: %d case(s); checks of the injector: %s; expectations: %s" %
          (len(rows), "pass" if ok else "FAIL", "all hold" if expect_ok else "FAIL"))
    return 0 if ok and (expect_ok or a.no_fail) else 1


if __name__ == "__main__":
    sys.exit(main())
