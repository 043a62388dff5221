#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""The DBC lines of the parameter messages (docs/params-dbc.txt) against our codec: merged into a
copy of firmware/protocol/auv.dbc and read with canmatrix, they must decode every frame
param-vectors prints (every op and reason, keys and binary32 values of every kind) to the values
it encoded, with the E2E CRC over the DBC's E2EDataID, and their value tables must name exactly
the ops and reasons of core/include/auv/core/param_protocol.hpp.

  check_params_dbc.py AUV_DBC PARAMS_DBC_TXT PARAM_PROTOCOL_HPP PARAM_VECTORS WORKDIR

Exit 0 pass, 1 fail, 77 skip (canmatrix not importable), 2 usage.
"""
import re
import struct
import subprocess
import sys
from pathlib import Path

# The DBC checker's own canmatrix import (exit 77 when it is missing) and its E2E CRC.
sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools"))
from dbc_check import canmatrix, e2e_crc  # noqa: E402

FAILS = []


def check(cond, msg):
    if not cond:
        FAILS.append(msg)
        print("FAIL:", msg)


def merged_dbc(auv_dbc, params_txt):
    """auv.dbc with the parameter lines: BU_ replaced, BO_ blocks before the first CM_, the
    rest at the end (as the lead will merge them)."""
    base = auv_dbc.read_text().splitlines()
    extra = params_txt.read_text().splitlines()
    bu = [l for l in extra if l.startswith("BU_:")]
    blocks, tail, cur = [], [], None
    for l in extra:
        if l.startswith("BO_ "):
            cur = [l]
            blocks.append(cur)
        elif l.startswith(" SG_ ") and cur is not None:
            cur.append(l)
        elif l.strip() and not l.startswith("BU_:"):
            cur = None
            tail.append(l)
    out = []
    inserted = False
    for l in base:
        if l.startswith("BU_:") and bu:
            out.append(bu[0])
            continue
        if l.startswith("CM_ ") and not inserted:
            for b in blocks:
                out.extend(b + [""])
            inserted = True
        out.append(l)
    out.extend(tail)
    return "\n".join(out) + "\n"


def enum_names(header, enum):
    m = re.search(r"enum class %s : std::uint8_t \{(.*?)\};" % enum, header, re.S)
    return {int(v): n for n, v in re.findall(r"(\w+) = (\d+)", m.group(1))} if m else {}


def main(argv):
    if len(argv) != 5:
        print(__doc__, file=sys.stderr)
        return 2
    auv_dbc, params_txt, hpp, vectors, work = (Path(a) for a in argv)
    work.mkdir(parents=True, exist_ok=True)
    merged = work / "auv_with_params.dbc"
    merged.write_text(merged_dbc(auv_dbc, params_txt))
    db = canmatrix.formats.loadp_flat(str(merged))
    req = db.frame_by_id(canmatrix.ArbitrationId(0x0D8))
    ack = db.frame_by_id(canmatrix.ArbitrationId(0x186))
    check(req is not None and req.name == "ParamReq", "ParamReq at 0x0D8")
    check(ack is not None and ack.name == "ParamAck", "ParamAck at 0x186")
    if FAILS:
        return 1
    base = canmatrix.formats.loadp_flat(str(auv_dbc))
    check(len(db.frames) == len(base.frames) + 2,
          f"the merged DBC keeps the {len(base.frames)} existing messages: {len(db.frames)} frames")
    header = hpp.read_text()
    for frame, sig, enum in ((req, "Op", "ParamOp"), (ack, "Reason", "ParamReason")):
        names = enum_names(header, enum)
        table = {int(k): v for k, v in frame.signal_by_name(sig).values.items()}
        check(names and table == names, f"{frame.name}.{sig} value table {table} == {enum} {names}")
        check(int(frame.signal_by_name(sig).max) == max(names), f"{frame.name}.{sig} max")
    for frame in (req, ack):
        check(int(frame.attributes.get("E2EDataID", -1)) == (0xA000 | frame.arbitration_id.id),
              f"{frame.name} E2EDataID")
        check(frame.signal_by_name("Value").is_float, f"{frame.name}.Value is a binary32 (SIG_VALTYPE_ 1)")
        for s in frame.signals:
            check(bool(s.comment), f"{frame.name}.{s.name} has a comment")
    lines = subprocess.run([str(vectors)], capture_output=True, text=True, check=True).stdout.splitlines()
    check(len(lines) > 0, "vectors printed")
    counters = {"REQ": 0, "ACK": 0}
    for line in lines:
        kind, a, key, value, *data = line.split()
        data = bytes(int(b) for b in data)
        frame = req if kind == "REQ" else ack
        sig = frame.decode(data)
        got = {k: v.raw_value for k, v in sig.items()}
        check(int(got["Op" if kind == "REQ" else "Reason"]) == int(a), f"{line}: op/reason {got}")
        check(int(got["Key"]) == int(key), f"{line}: key")
        want = struct.unpack("<f", struct.pack("<I", int(value)))[0]
        v = got["Value"]
        check(struct.pack("<f", float(v)) == struct.pack("<f", want), f"{line}: value {v} != {want}")
        check(int(got["AliveCounter"]) == counters[kind], f"{line}: counter")
        counters[kind] = (counters[kind] + 1) % 15
        data_id = int(frame.attributes["E2EDataID"])
        check(int(got["Crc"]) == e2e_crc(data_id, data), f"{line}: CRC")
    if FAILS:
        print(f"{len(FAILS)} check(s) failed")
        return 1
    print(f"params DBC: {len(lines)} frames agree with the codec")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
