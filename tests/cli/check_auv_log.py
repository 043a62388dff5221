#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""auv-log against auv-sim: the values it decodes from auv-sim's bus log with the DBC alone
equal the values auv-sim wrote into its CSV, its E2E verdicts name exactly the faults planted in
a copy of the log, and bad input is an error with exit 2.

  check_auv_log.py AUV_LOG AUV_SIM WORKDIR
"""
import csv
import subprocess
import sys
from pathlib import Path

FAILS = []


def check(cond, msg):
    if not cond:
        FAILS.append(msg)
        print("FAIL:", msg)


def run(cmd, **kw):
    return subprocess.run([str(c) for c in cmd], capture_output=True, text=True, timeout=120, **kw)


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools"))
from e2e_ref import e2e_crc  # noqa: E402 (the tools' own reference, beside auv-log)


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    tool, sim, work = Path(argv[0]), Path(argv[1]), Path(argv[2])
    work.mkdir(parents=True, exist_ok=True)
    scn = work / "logcheck.scn"
    # The disturbed case: the thrusters and the vehicle move in every channel.
    scn.write_text("name = logcheck\nduration_s = 6\ndisturbance.scale = 1\n")
    r = run([sim, "--controller", "ntsm", "--no-plots", "--out", work / "sim", "--log", work / "log", scn])
    if r.returncode != 0:
        print(r.stdout, r.stderr)
        check(False, f"auv-sim failed ({r.returncode})")
        return 1
    log = work / "log" / "logcheck_ntsm_double.log"
    sim_rows = rows(work / "sim" / "logcheck_ntsm_double.csv")

    r = run([tool, "csv", log, "--out", work / "csv"])
    check(r.returncode == 0, f"auv-log csv exit {r.returncode}: {r.stderr}")
    nav_x = rows(work / "csv" / "NavPosX.csv")
    nav_att = rows(work / "csv" / "NavAtt.csv")
    thr = rows(work / "csv" / "ThrCmd01.csv")
    check(len(nav_x) == len(sim_rows), f"{len(nav_x)} NavPosX frames, auv-sim wrote {len(sim_rows)} rows")
    # The navigation frames carry the plant state quantised to the DBC's LSB (1e-4 m, 1e-4 rad);
    # the thruster frames carry exactly what auv-sim reports in % (the same raw value).
    for i, (s, n, a, t) in enumerate(zip(sim_rows, nav_x, nav_att, thr)):
        check(abs(float(s["x_m"]) - float(n["X_m"])) <= 0.5e-4 + 1e-12, f"row {i}: x {s['x_m']} vs {n['X_m']}")
        check(abs(float(s["psi_rad"]) - float(a["Psi_rad"])) <= 0.5e-4 + 1e-12,
              f"row {i}: psi {s['psi_rad']} vs {a['Psi_rad']}")
        check(float(s["thr0_pct"]) == float(t["Thr0_%"]), f"row {i}: thr0 {s['thr0_pct']} vs {t['Thr0_%']}")
        check(abs(float(n["time_s"]) - float(s["t_s"])) < 1e-6, f"row {i}: time {n['time_s']} vs {s['t_s']}")
        check(int(n["SampleIndex"]) == i, f"row {i}: sample index {n['SampleIndex']}")
        if FAILS:
            break
    verdicts = {r["e2e"] for r in nav_x[1:]} | {r["e2e"] for r in thr[1:]}
    check(verdicts == {"ok"}, f"clean log verdicts {verdicts}")
    check(nav_x[0]["e2e"] == "first", f"first frame verdict {nav_x[0]['e2e']}")
    status = rows(work / "csv" / "CtrlStatus.csv")
    check(status and status[0]["Mode_label"] == "Running", f"mode label {status[0] if status else None}")

    # Plant faults in a copy: a CRC flipped (NavPosY frame 3), a frame dropped (NavDepth frame 5),
    # one repeated (NavAtt frame 7), a counter of 15 with a right CRC (NavPosX frame 9), a short
    # frame (ThrCmd23 frame 2), a foreign id.
    lines = log.read_text().splitlines()
    seen, out = {}, []
    for line in lines:
        ts, iface, frame = line.split()
        ident, data = frame.split("#")
        k = seen[ident] = seen.get(ident, -1) + 1
        b = bytearray.fromhex(data)
        if ident == "101" and k == 3:
            b[0] ^= 0x01
        elif ident == "102" and k == 5:
            continue
        elif ident == "103" and k == 7:
            out.append(line)
        elif ident == "100" and k == 9:
            b[1] = (b[1] & 0xF0) | 0x0F
            b[0] = e2e_crc(0xA100, b)  # NavPosX's data id
        elif ident == "121" and k == 2:
            b = b[:7]
        out.append(f"{ts} {iface} {ident}#{b.hex().upper()}")
    out.append("(0000000001.000000) mem0 7FF#00")
    bad = work / "faulty.log"
    bad.write_text("\n".join(out) + "\n")
    r = run([tool, "csv", bad, "--out", work / "csv_bad"])
    check(r.returncode == 0, f"auv-log csv on the faulty log exit {r.returncode}: {r.stderr}")

    def verdict(msg, k):
        return rows(work / "csv_bad" / f"{msg}.csv")[k]["e2e"]

    check(verdict("NavPosY", 3) == "crc", f"flipped CRC: {verdict('NavPosY', 3)}")
    # The receiver's view: the corrupted frame counts as lost.
    check(verdict("NavPosY", 4) == "gap:1", f"after a CRC error: {verdict('NavPosY', 4)}")
    check(verdict("NavPosY", 5) == "ok", f"two after a CRC error: {verdict('NavPosY', 5)}")
    check(verdict("NavDepth", 5) == "gap:1", f"dropped frame: {verdict('NavDepth', 5)}")
    check(verdict("NavAtt", 8) == "repeated", f"repeated frame: {verdict('NavAtt', 8)}")
    check(verdict("NavPosX", 9) == "counter15", f"counter 15: {verdict('NavPosX', 9)}")
    check(verdict("ThrCmd23", 2) == "length", f"short frame: {verdict('ThrCmd23', 2)}")
    r = run([tool, "summary", bad])
    check(r.returncode == 0 and "0x7FF (not in the DBC)" in r.stdout, f"summary: {r.stdout[-400:]}")

    r = run([tool, "plot", log, "--out", work / "fig", "--name", "case"])
    if r.returncode == 2 and "matplotlib" in r.stderr:
        print("note: matplotlib missing, figures not checked")
    else:
        check(r.returncode == 0, f"plot exit {r.returncode}: {r.stderr}")
        for suffix in ("_xyz.png", "_3d.png", "_att.png", "_thr.png", "_status.png"):
            p = work / "fig" / f"case{suffix}"
            check(p.is_file() and p.stat().st_size > 1000, f"figure {p.name} missing")

    # A log for a real bus: the interface name canplayer -I maps frames onto.
    r = run([sim, "--controller", "ntsm", "--no-plots", "--out", work / "sim2", "--log", work / "log2",
             "--log-iface", "vcan7", scn])
    check(r.returncode == 0, f"auv-sim --log-iface exit {r.returncode}: {r.stderr}")
    r = run([tool, "csv", work / "log2" / "logcheck_ntsm_double.log", "--out", work / "csv2"])
    ifaces = {x["iface"] for x in rows(work / "csv2" / "NavPosX.csv")} if r.returncode == 0 else set()
    check(ifaces == {"vcan7"}, f"--log-iface vcan7 wrote {ifaces}")
    for name in ("", "a b", "x" * 16, "vcan0#"):
        r = run([sim, "--log", work / "log3", "--log-iface", name, scn])
        check(r.returncode == 2 and "--log-iface" in r.stderr, f"--log-iface {name!r}: exit {r.returncode}")

    # Bad input: exit 2 and one line naming the problem, never a traceback.
    garbage = work / "garbage.log"
    garbage.write_text("(0000000000.000000) mem0 100#B000000000000000\nthis is not candump\n")
    empty = work / "empty.log"
    empty.write_text("")
    for args, what in (([ "csv", garbage, "--out", work / "x"], "garbage.log:2"),
                       (["summary", empty], "no frame"),
                       (["summary", work / "missing.log"], "cannot read"),
                       (["summary", log, "--dbc", work / "nope.dbc"], "no such DBC"),
                       (["csv", log], "--out"),
                       (["frobnicate", log], "invalid choice")):
        r = run([tool] + args)
        check(r.returncode == 2, f"{args[0]} {what}: exit {r.returncode}")
        check(what in r.stderr and "Traceback" not in r.stderr, f"{what}: stderr {r.stderr[-300:]!r}")
    r = run([tool, "--help"])
    check(r.returncode == 0 and "E2E verdict" in r.stdout, "--help")
    print("auv-log:", "FAIL" if FAILS else "ok", f"({len(FAILS)} failures)")
    return 1 if FAILS else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
