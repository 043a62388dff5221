#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""tools/auv-log decodes every message of the bus with the DBC alone: a candump log of the frames
`auv-dbc-vectors encode` prints (our encoders; dbc_check proves the DBC decodes them to the values
stated) goes through `auv-log csv`, and each message's CSV must carry those values in physical
units, under columns named with the DBC's units, value-table labels beside, multiplexed signals
only in the frames of their kind, and E2E verdicts first then ok. `auv-log plot` must draw the
telemetry figure, `auv-log summary` list every message without an E2E error.

  check_auv_log_messages.py AUV_LOG AUV_DBC_VECTORS AUV_DBC WORKDIR

Exit 0 pass, 1 fail, 77 skip (canmatrix not importable), 2 usage.
"""
import csv
import logging
import struct
import subprocess
import sys
from decimal import Decimal
from pathlib import Path

logging.getLogger("canmatrix").setLevel(logging.ERROR)
try:
    import canmatrix.formats  # auv-log needs it; here: the signals' LSBs
except ImportError as exc:
    print(f"SKIP: python module canmatrix not importable ({exc})", file=sys.stderr)
    sys.exit(77)

FAILS = []
# Units of the DBC that the CSV columns must name (one signal of each kind of message).
UNITS = {("TlmXA", "Ref"): "m", ("TlmThetaB", "Z3"): "rad/s^2", ("TlmPsiA", "Z2"): "rad/s",
         ("TlmZC", "U"): "m/s^2", ("MisData", "StartStep"): "step", ("NavPosX", "X"): "m"}
LABELS = {("MisData", "FrameKind"), ("MisAck", "Status"), ("MisAck", "Code"), ("ParamReq", "Op"),
          ("ParamAck", "Reason")}
MUST = ("MisData", "MisAck", "ParamReq", "ParamAck", "TlmXA", "TlmPsiC")


def check(cond, msg):
    if not cond:
        FAILS.append(msg)
        print("FAIL:", msg)
    return cond


def main(argv):
    if len(argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    tool, vectors, dbc, work = (Path(a) for a in argv)
    db = next(iter(canmatrix.formats.loadp(str(dbc)).values()))
    lsb = {(fr.name, s.name): Decimal(s.factor) for fr in db.frames for s in fr.signals}
    work.mkdir(parents=True, exist_ok=True)
    out = subprocess.run([str(vectors), "encode"], capture_output=True, text=True, check=True).stdout
    log, want = [], {}
    for i, line in enumerate(out.splitlines()):
        parts = line.split()
        name, fid, data = parts[0], parts[1], parts[2]
        log.append(f"({1000 + i // 100:010d}.{(i % 100) * 10000:06d}) vcan0 {fid}#{data}")
        want.setdefault(name, []).append(dict(kv.split("=", 1) for kv in parts[3:]))
    path = work / "vectors.log"
    path.write_text("\n".join(log) + "\n")
    r = subprocess.run([str(tool), "csv", str(path), "--out", str(work / "csv"), "--dbc", str(dbc)],
                       capture_output=True, text=True)
    if not check(r.returncode == 0, f"auv-log csv exit {r.returncode}: {r.stderr}"):
        return 1
    for name in MUST:
        check(name in want, f"the vectors have no {name}")
    compared = 0
    for name, rows_want in sorted(want.items()):
        with open(work / "csv" / f"{name}.csv", newline="") as f:
            reader = csv.reader(f)
            header = next(reader)
            rows = list(reader)
        check(len(rows) == len(rows_want), f"{name}: {len(rows)} CSV rows, {len(rows_want)} frames")
        for k, (row, values) in enumerate(zip(rows, rows_want)):
            got = dict(zip(header, row))
            check(got["e2e"] == ("first" if k == 0 else "ok"), f"{name} row {k}: e2e {got['e2e']}")
            for sig, text in values.items():
                col = sig if sig in header else next((c for c in header if c.startswith(sig + "_")
                                                      and c != sig + "_label"), None)
                if not check(col is not None, f"{name}: no column for {sig} in {header}"):
                    continue
                if "Value" == sig:  # binary32: bit for bit, the sign of zero included
                    same = struct.pack("<f", float(got[col])) == struct.pack("<f", float(text))
                    check(same, f"{name} row {k}: {sig} {got[col]} != {text}")
                else:
                    # the CSV holds the DBC's value, the vector the encoder's input: within half
                    # an LSB (an integer signal: exactly)
                    tol = lsb[(name, sig)] / 2 if lsb[(name, sig)] != 1 else Decimal(0)
                    check(got[col] != "" and abs(Decimal(got[col]) - Decimal(text)) <= tol,
                          f"{name} row {k}: {sig} {got[col]!r} != {text}")
                compared += 1
            if name == "MisData":  # the other kinds' signals stay empty
                kind = int(values["FrameKind"])
                for other in ("HeaderMissionId", "DataFrameIndex", "StartMissionId"):
                    mine = ("HeaderMissionId", "DataFrameIndex", "StartMissionId")[kind] == other
                    check((got[other] != "") == mine, f"MisData row {k} (kind {kind}): {other} = {got[other]!r}")
        for (msg, sig), unit in UNITS.items():
            if msg == name:
                check(f"{sig}_{unit}" in header, f"{name}: no column {sig}_{unit} in {header}")
        for msg, sig in LABELS:
            if msg == name:
                check(f"{sig}_label" in header and all(dict(zip(header, r))[f"{sig}_label"] for r in rows),
                      f"{name}: labels of {sig}")
    r = subprocess.run([str(tool), "summary", str(path), "--dbc", str(dbc)], capture_output=True, text=True)
    check(r.returncode == 0, f"auv-log summary exit {r.returncode}")
    for name in MUST:
        line = next((l for l in r.stdout.splitlines() if l.split()[:1] == [name]), "")
        # columns: message frames rate ok first gap repeated crc counter15 length remote not-ours
        cells = line.split()
        check(len(cells) == 12 and cells[7:11] == ["0", "0", "0", "0"] and cells[6] == "0",
              f"summary of {name}: {line!r}")
    r = subprocess.run([str(tool), "plot", str(path), "--out", str(work / "fig"), "--name", "v", "--dbc", str(dbc)],
                       capture_output=True, text=True)
    if r.returncode == 2 and "matplotlib" in r.stderr:
        print("note: matplotlib missing, the figure is not checked")
    else:
        fig = work / "fig" / "v_telemetry.png"
        check(r.returncode == 0 and fig.is_file() and fig.stat().st_size > 5000,
              f"plot exit {r.returncode}, {fig.name}: {r.stderr[-300:]}")
    print(f"auv-log: {compared} values of {len(want)} messages compared,", "FAIL" if FAILS else "ok")
    return 1 if FAILS else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
