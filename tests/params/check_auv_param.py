#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""auv-param over the in-process bus (--sim): list, get and set against the firmware's own
control task and parameter server, every refusal reason with its message and exit 1, bad input
with one error line and exit 2.

  check_auv_param.py AUV_PARAM WORKDIR
"""
import struct
import subprocess
import sys
from pathlib import Path

FAILS = []


def check(cond, msg):
    if not cond:
        FAILS.append(msg)
        print("FAIL:", msg)


def f32(v):
    """The binary32 nearest to v, as auv-param prints it (%.9g)."""
    return "%.9g" % struct.unpack("<f", struct.pack("<f", v))[0]


def q16(v):
    """v as Q16.16 holds it (round to nearest, ties away), printed as binary32 (exact)."""
    raw = int(abs(v) * 65536 + 0.5) * (1 if v >= 0 else -1)
    return f32(raw / 65536.0)


class Tool:
    def __init__(self, exe, scn):
        self.exe, self.scn = str(exe), str(scn)

    def run(self, *args, sim=True):
        cmd = [self.exe] + (["--sim", self.scn] if sim else []) + [str(a) for a in args]
        return subprocess.run(cmd, capture_output=True, text=True, timeout=60)


def values(stdout):
    """name -> value text of the lines 'name = value [unit] ...'."""
    out = {}
    for line in stdout.splitlines():
        if " = " in line:
            name, rest = line.split(" = ", 1)
            out[name] = rest.split()[0]
    return out


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    work = Path(argv[1])
    work.mkdir(parents=True, exist_ok=True)
    scn = work / "param.scn"
    # Values of the scenario reach the controller's configuration, and the tool reads them back.
    scn.write_text("name = paramcheck\nntsm.x.j = 0.7\nobserver_bandwidth_rad_s = 12\n"
                   "controller.coast_max_periods = 30\n")
    t = Tool(argv[0], scn)

    r = t.run("--help", sim=False)
    check(r.returncode == 0 and r.stdout.startswith("usage: auv-param") and not r.stderr, "--help")

    # list: one row per parameter, each id once, the values the same as get's.
    r = t.run("list")
    check(r.returncode == 0, f"list: exit {r.returncode} {r.stderr}")
    rows = [l.split() for l in r.stdout.splitlines() if l.startswith("0x")]
    ids = [row[0] for row in rows]
    check(len(rows) > 0 and len(set(ids)) == len(ids), "list: ids unique")
    listed = {row[1]: row[2].rstrip("~") for row in rows}
    for name in ("ntsm.x.j", "observer_bandwidth_rad_s", "controller.coast_max_periods"):
        check(name in listed, f"list has {name}")
    g = t.run("get", *listed.keys())
    check(g.returncode == 0, f"get all: exit {g.returncode} {g.stderr}")
    check(values(g.stdout) == listed, "get gives the values list gives")
    check(listed.get("ntsm.x.j") == f32(0.7), f"scenario value read back: {listed.get('ntsm.x.j')}")
    check(listed.get("observer_bandwidth_rad_s") == "12", "observer bandwidth from the scenario")
    check(listed.get("controller.coast_max_periods") == "30", "coast bound from the scenario")
    # By id, and the inexact mark of a double the wire cannot carry exactly.
    r = t.run("get", "0x0102")
    check(r.returncode == 0 and values(r.stdout).get("ntsm.x.j") == f32(0.7) and "inexact" in r.stdout,
          f"get by id, inexact in double: {r.stdout!r}")
    r = t.run("--scalar", "float", "get", "258")
    check(r.returncode == 0 and "inexact" not in r.stdout, f"float holds a binary32 exactly: {r.stdout!r}")

    # set: one commit, the values in force printed after it.
    r = t.run("set", "ntsm.x.j=0.75", "ntsm.y.sigma=0.9", "controller.sensor_timeout_periods=5")
    v = values(r.stdout)
    check(r.returncode == 0 and r.stdout.count("(in force)") == 3, f"set three: {r.stdout!r} {r.stderr!r}")
    check(v.get("ntsm.x.j") == f32(0.75) and v.get("ntsm.y.sigma") == f32(0.9) and
          v.get("controller.sensor_timeout_periods") == "5", f"set values in force: {v}")
    # Fixed point: the ack says how Q16.16 holds the value.
    r = t.run("--scalar", "fixed", "set", "ntsm.x.j=0.6")
    check(r.returncode == 0 and values(r.stdout).get("ntsm.x.j") == q16(0.6) and "is held as" in r.stdout,
          f"fixed set: {r.stdout!r}")
    # Armed: allowed changes go through, guarded ones are refused with their reason.
    r = t.run("--armed", "set", "ntsm.x.j=0.73", "controller.coast_max_periods=10")
    check(r.returncode == 0, f"armed small gain step and a timeout: {r.stdout!r} {r.stderr!r}")

    def refused(args, words, name):
        res = t.run(*args)
        lines = res.stderr.strip().splitlines()
        check(res.returncode == 1, f"{name}: exit {res.returncode}")
        check(len(lines) >= 1 and lines[0].startswith("auv-param: refused:") and all(w in lines[0] for w in words),
              f"{name}: message {res.stderr!r}")
        check(any("nothing applied" in l for l in lines), f"{name}: says nothing applied")
        check("(in force)" not in res.stdout, f"{name}: nothing reported in force")

    refused(["--armed", "set", "observer_bandwidth_rad_s=20"], ["refused while armed", "observer"], "armed observer")
    refused(["--armed", "set", "thruster.2.full_scale_n=3000"], ["refused while armed", "ESC"], "armed full scale")
    refused(["--armed", "set", "ntsm.x.j=1.4"], ["refused while armed", "10 %"], "armed big gain step")
    # The first refusal discards what was staged before it: a set is all or nothing.
    res = t.run("--armed", "set", "ntsm.x.j=0.71", "observer_bandwidth_rad_s=20")
    check(res.returncode == 1 and "1 staged set(s) discarded" in res.stderr, f"partial set discarded: {res.stderr!r}")
    refused(["set", "ntsm.x.j=5000"], ["out of range", "[0.001, 1000]"], "out of range")
    refused(["set", "ntsm.x.lambda=2"], ["out of range", "(1, 2)"], "open bound")
    refused(["set", "controller.sensor_timeout_periods=2.5"], ["whole number"], "count with a fraction")
    refused(["--scalar", "fixed", "set", "ntsm.x.lambda=1.000001"], ["cannot hold", "rounds onto"], "fixed bound")
    refused(["set", "controller.max_latency_periods=2"], ["rule between parameters"], "inconsistent")
    r = t.run("set", "controller.max_latency_periods=2", "controller.sensor_timeout_periods=4")
    check(r.returncode == 0, f"consistent together: {r.stderr!r}")

    # Bad input: one error line, exit 2, before anything is sent.
    bad = [
        ([], False), (["list"], False), (["--iface", "vcan0", "--sim", scn, "list"], False),
        (["--bogus", "list"], True), (["frobnicate"], True), (["get"], True), (["get", "no.such"], True),
        (["get", "0x9999"], True), (["set", "ntsm.x.j"], True), (["set", "ntsm.x.j=abc"], True),
        (["set", "ntsm.x.j=nan"], True), (["set", "ntsm.x.j=1e39"], True), (["list", "extra"], True),
        (["--scalar", "quad", "list"], True), (["--iface", "vcan0", "--armed", "list"], False),
        (["--sim", work / "missing.scn", "list"], False),
    ]
    for args, sim in bad:
        res = t.run(*args, sim=sim)
        lines = res.stderr.strip().splitlines()
        check(res.returncode == 2 and len(lines) == 1 and lines[0].startswith("auv-param: error:"),
              f"bad input {args}: exit {res.returncode}, stderr {res.stderr!r}")
    if FAILS:
        print(f"{len(FAILS)} check(s) failed")
        return 1
    print("auv-param: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
