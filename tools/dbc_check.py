#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Proves that firmware/protocol/auv.dbc and our C++ codec (core/protocol) describe the same bus.

  dbc_check.py --dbc firmware/protocol/auv.dbc --vectors build/.../auv-dbc-vectors

1. Static rules on the DBC: DBName set, 8-byte standard frames (VFrameFormat StandardCAN),
   Intel byte order, E2E header (Crc 0|8, AliveCounter 8|4), no overlapping signals, cycle time
   and rate group set, E2EDataID unique and equal to 0xA000 | id, ranges representable in the raw
   bits, GenSigStartValue defined, a comment on every signal, thruster commands in %.
2. Our encoder -> DBC: every frame `auv-dbc-vectors encode` prints is decoded with canmatrix; each
   signal must equal the physical input within half an LSB, the CRC must equal an independent
   CRC-8 SAE J1850 over [data id low, data id high, bytes 1..7], the counter must run 0..14.
3. DBC -> our decoder: frames built with canmatrix (plus the CRC computed here) are fed to
   `auv-dbc-vectors decode`; the values it reports must equal canmatrix's own decode, and the bad
   frames among them (CRC, length, counter, range, sample mismatch) must be rejected as expected.

Exit 0 pass, 1 fail, 77 skip (canmatrix not importable: the reason is printed), 2 usage.
"""
import argparse
import logging
import random
import subprocess
import sys
from decimal import Decimal

# canmatrix logs a warning for every optional format whose module is missing (ldf, xls,
# ...) while it is imported; this tool reads only DBC, so those lines are noise.
_CANMATRIX_LOG = logging.getLogger("canmatrix.formats")
_CANMATRIX_LOG.setLevel(logging.ERROR)
try:
    import canmatrix
    import canmatrix.formats
except ImportError as exc:  # pragma: no cover - depends on the machine
    print(f"SKIP: python module canmatrix not importable by {sys.executable} ({exc}); "
          "install Debian's python3-canmatrix and run with /usr/bin/python3", file=sys.stderr)
    sys.exit(77)
_CANMATRIX_LOG.setLevel(logging.NOTSET)  # its load errors are real

FAILURES = []


def fail(msg):
    FAILURES.append(msg)
    print("FAIL:", msg)


def crc8_sae_j1850(data):
    crc = 0xFF
    for b in data:
        crc ^= b
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1D) & 0xFF if crc & 0x80 else (crc << 1) & 0xFF
    return crc ^ 0xFF


def e2e_crc(data_id, frame_bytes):
    return crc8_sae_j1850(bytes([data_id & 0xFF, data_id >> 8]) + bytes(frame_bytes[1:8]))


def load_db(path):
    dbs = canmatrix.formats.loadp(path)
    if len(dbs) != 1:
        fail(f"expected one matrix in {path}, got {len(dbs)}")
    return next(iter(dbs.values()))


def data_id(db, frame):
    v = frame.attribute("E2EDataID", db)
    return int(v) if v is not None else None


def static_checks(db):
    if not db.attribute("DBName"):
        fail("no DBName attribute")
    if "GenSigStartValue" not in db.signal_defines:
        fail("GenSigStartValue is not defined for signals")
    seen_ids = {}
    seen_data_ids = {}
    for fr in db.frames:
        fid = fr.arbitration_id.id
        name = fr.name
        if fr.arbitration_id.extended or fid > 0x7FF:
            fail(f"{name}: not a standard 11-bit id")
        if fr.size != 8:
            fail(f"{name}: DLC {fr.size}, expected 8")
        if fid in seen_ids:
            fail(f"{name}: id 0x{fid:X} also used by {seen_ids[fid]}")
        seen_ids[fid] = name
        did = data_id(db, fr)
        if did is None or did == 0:
            fail(f"{name}: no E2EDataID")
        elif did in seen_data_ids:
            fail(f"{name}: E2EDataID 0x{did:X} also used by {seen_data_ids[did]}")
        elif did != (0xA000 | fid):
            fail(f"{name}: E2EDataID 0x{did:X} breaks the rule 0xA000 | id")
        seen_data_ids[did] = name
        if not fr.cycle_time:
            fail(f"{name}: no GenMsgCycleTime")
        if fr.attribute("VFrameFormat", db) != "StandardCAN":
            fail(f"{name}: VFrameFormat {fr.attribute('VFrameFormat', db)}, expected StandardCAN")
        if fr.attribute("AuvRateGroup", db) not in ("ControlRate", "Fixed"):
            fail(f"{name}: AuvRateGroup missing")
        sigs = {s.name: s for s in fr.signals}
        crc, ctr = sigs.get("Crc"), sigs.get("AliveCounter")
        if not crc or (crc.start_bit, crc.size, crc.is_signed) != (0, 8, False):
            fail(f"{name}: E2E Crc signal must be 0|8 unsigned")
        if not ctr or (ctr.start_bit, ctr.size, ctr.is_signed, int(ctr.max)) != (8, 4, False, 14):
            fail(f"{name}: E2E AliveCounter signal must be 8|4 unsigned, max 14")
        used = [None] * 64
        for s in fr.signals:
            if not (s.comment or "").strip():
                fail(f"{name}.{s.name}: no comment")
            if s.name.startswith("Thr") and s.unit != "%":
                fail(f"{name}.{s.name}: unit '{s.unit}', thruster commands are in %")
            if not s.is_little_endian:
                fail(f"{name}.{s.name}: not Intel byte order")
            for bit in range(s.start_bit, s.start_bit + s.size):
                if bit >= 64:
                    fail(f"{name}.{s.name}: beyond 64 bits")
                elif used[bit]:
                    fail(f"{name}.{s.name}: overlaps {used[bit]} at bit {bit}")
                else:
                    used[bit] = s.name
            lo_raw = -(1 << (s.size - 1)) if s.is_signed else 0
            hi_raw = (1 << (s.size - 1)) - 1 if s.is_signed else (1 << s.size) - 1
            lo = s.offset + s.factor * lo_raw
            hi = s.offset + s.factor * hi_raw
            if s.min < lo or s.max > hi:
                fail(f"{name}.{s.name}: range [{s.min}, {s.max}] not representable in [{lo}, {hi}]")
    print(f"static: {len(db.frames)} frames checked")


def decode_value(sig, raw_bytes, fr):
    return fr.decode(bytearray(raw_bytes))[sig].phys_value


def check_encoder(db, vectors):
    out = subprocess.run([vectors, "encode"], check=True, capture_output=True, text=True).stdout
    by_id = {fr.arbitration_id.id: fr for fr in db.frames}
    counters = {}
    covered = set()
    n = 0
    for line in out.splitlines():
        parts = line.split()
        name, fid, hexdata = parts[0], int(parts[1], 16), bytes.fromhex(parts[2])
        values = dict(kv.split("=", 1) for kv in parts[3:])
        fr = by_id.get(fid)
        if fr is None:
            fail(f"encoder produced id 0x{fid:X} that the DBC does not define")
            continue
        if fr.name != name:
            fail(f"id 0x{fid:X}: codec calls it {name}, the DBC {fr.name}")
        if len(hexdata) != fr.size:
            fail(f"{name}: {len(hexdata)} bytes, DBC says {fr.size}")
            continue
        decoded = fr.decode(bytearray(hexdata))
        missing = {s.name for s in fr.signals} - set(values)
        if missing:
            fail(f"{name}: vector does not state {sorted(missing)}")
        for sig_name, text in values.items():
            if sig_name not in decoded:
                fail(f"{name}: codec sets {sig_name}, unknown to the DBC")
                continue
            sig = fr.signal_by_name(sig_name)
            got = decoded[sig_name].phys_value
            want = Decimal(text)
            tol = sig.factor / 2 + abs(want) * Decimal("1e-15")
            if abs(Decimal(got) - want) > tol:
                fail(f"{name}.{sig_name}: DBC decodes {got}, codec input was {want} (tol {tol})")
            covered.add((name, sig_name))
        want_crc = e2e_crc(data_id(db, fr), hexdata)
        if hexdata[0] != want_crc:
            fail(f"{name}: CRC 0x{hexdata[0]:02X}, independent CRC 0x{want_crc:02X}")
        ctr = hexdata[1] & 0x0F
        if fid in counters and ctr != (counters[fid] + 1) % 15:
            fail(f"{name}: counter {ctr} after {counters[fid]}")
        if ctr > 14:
            fail(f"{name}: counter 15 sent")
        counters[fid] = ctr
        n += 1
    untested = {(fr.name, s.name) for fr in db.frames for s in fr.signals} - covered
    if untested:
        fail(f"signals never produced by the encoder vectors: {sorted(untested)}")
    print(f"encoder -> DBC: {n} frames compared")


class FrameBuilder:
    """Builds frames with canmatrix from raw values and protects them with our E2E rule."""

    def __init__(self, db):
        self.db = db
        self.by_name = {fr.name: fr for fr in db.frames}
        self.counters = {}

    def build(self, name, raw, counter=None, corrupt_crc=False):
        """raw: signal name -> raw integer (missing signals are 0)."""
        fr = self.by_name[name]
        if counter is None:
            counter = self.counters.get(name, -1) + 1
            counter %= 15
        self.counters[name] = counter
        # canmatrix 0.9.5: Frame.encode() packs raw values; the DBC's scaling is applied here,
        # physical -> raw through Signal.phys2raw(), so that the DBC factors are exercised.
        raw_out = {}
        for s in fr.signals:
            r = raw.get(s.name, 0)
            phys = s.offset + s.factor * Decimal(r)
            raw_out[s.name] = s.phys2raw(phys)
            if raw_out[s.name] != r:
                fail(f"{name}.{s.name}: DBC phys2raw({phys}) = {raw_out[s.name]}, expected {r}")
        raw_out["AliveCounter"] = counter
        raw_out["Crc"] = 0
        data = bytearray(fr.encode(raw_out))
        data[0] = e2e_crc(data_id(self.db, fr), data)
        if corrupt_crc:
            data[0] ^= 0x5A
        return fr.arbitration_id.id, bytes(data)


def check_decoder(db, vectors):
    rng = random.Random(20230959)
    fb = FrameBuilder(db)
    lines = []      # (id, bytes) fed to our decoder
    expect = []     # per line: (status, group or None, expected values dict or None)

    def feed(fid, data, status, group=None, values=None):
        lines.append((fid, data))
        expect.append((status, group, values))

    def phys_of(name, data):
        fr = fb.by_name[name]
        return {k: v.phys_value for k, v in fr.decode(bytearray(data)).items()}

    index = 65530
    for k in range(12):
        raw = {
            "X": rng.randint(-2147483647, 2147483647),
            "Y": rng.randint(-2147483647, 2147483647),
            "Z": rng.randint(-1000000, 110000000),
            "Theta": rng.randint(-15708, 15708),
            "Psi": rng.randint(-31416, 31416),
            "SampleIndex": index & 0xFFFF,
        }
        if k == 0:
            raw.update(X=-2147483647, Y=2147483647, Z=-1000000, Theta=-15708, Psi=31416)
        if k == 1:
            raw.update(Z=110000000, Theta=15708, Psi=-31416)
        names = ["NavPosX", "NavPosY", "NavDepth", "NavAtt"]
        rng.shuffle(names)
        want = {}
        frames = [(n, fb.build(n, raw)) for n in names]
        for n, (_, data) in frames:
            want.update({s: v for s, v in phys_of(n, data).items() if s not in ("Crc", "AliveCounter")})
        for i, (n, (fid, data)) in enumerate(frames):
            last = i == len(frames) - 1
            feed(fid, data, "Accepted", "NavSample" if last else None, want if last else None)
        index += 1

    # Bad navigation frames, each dropped.
    raw = {"X": 1, "Y": 2, "Z": 3, "Theta": 4, "Psi": 5, "SampleIndex": index & 0xFFFF}
    fid, data = fb.build("NavPosX", raw, corrupt_crc=True)
    feed(fid, data, "BadCrc")
    fid, data = fb.build("NavPosY", raw)
    feed(fid, data[:7], "WrongLength")
    fid, data = fb.build("NavDepth", raw)
    feed(fid, data, "Accepted")
    feed(fid, data, "Repeated")
    fid, data = fb.build("NavAtt", dict(raw, Theta=16000))
    feed(fid, data, "OutOfRange")
    fid, data = fb.build("NavPosX", dict(raw, SampleIndex=(index - 1) & 0xFFFF))
    feed(fid, data, "Mismatch")
    index += 1

    for k in range(6):
        raw = {f"Thr{i}": rng.randint(-8192, 8191) for i in range(8)}
        raw["SampleIndex"] = rng.randint(0, 65535) if k == 0 else (raw_prev_index + 1) & 0xFFFF
        raw_prev_index = raw["SampleIndex"]
        if k == 1:
            raw.update({f"Thr{i}": (-8192 if i % 2 else 8191) for i in range(8)})
        want = {}
        names = ["ThrCmd01", "ThrCmd23", "ThrCmd45", "ThrCmd67"]
        frames = [(n, fb.build(n, raw)) for n in names]
        for n, (_, data) in frames:
            want.update({s: v for s, v in phys_of(n, data).items() if s not in ("Crc", "AliveCounter")})
        for i, (n, (fid, data)) in enumerate(frames):
            last = i == len(frames) - 1
            feed(fid, data, "Accepted", "ThrCmd" if last else None, want if last else None)
    fid, data = fb.build("ThrCmd01", {"Thr0": 8191, "Thr1": -8192, "SampleIndex": 1}, counter=15)
    feed(fid, data, "BadCounter")

    faults = ["SensorTimeout", "CrcErrorSeen", "CounterErrorSeen", "LengthErrorSeen",
              "RangeErrorSeen", "MismatchSeen", "DecouplingGuard", "OutputSaturated",
              "NonFiniteOutput", "CycleOverrun", "BusError", "TxOverflow", "StaleSampleSeen",
              "LateSampleSeen"]
    for k in range(6):
        raw = {"Mode": k % 4, "SampleIndex": rng.randint(0, 65535), "SampleAge": rng.randint(0, 255)}
        raw.update({f: rng.randint(0, 1) for f in faults})
        fid, data = fb.build("CtrlStatus", raw)
        want = {s: v for s, v in phys_of("CtrlStatus", data).items() if s not in ("Crc", "AliveCounter")}
        feed(fid, data, "Accepted", "CtrlStatus", want)
    fid, data = fb.build("CtrlStatus", {"Mode": 9})
    feed(fid, data, "OutOfRange")
    for k in range(4):
        raw = {s: rng.randint(0, 255) for s in ["CrcErrors", "CounterErrors", "LengthErrors",
                                                "RangeErrors", "MismatchErrors", "IncompleteSamples"]}
        fid, data = fb.build("CtrlErrors", raw)
        want = {s: v for s, v in phys_of("CtrlErrors", data).items() if s not in ("Crc", "AliveCounter")}
        feed(fid, data, "Accepted", "CtrlErrors", want)
    # Supervisor command and the controller's arming answer.
    for k in range(5):
        raw = {"Command": k, "CommandSeq": rng.randint(0, 255)}
        fid, data = fb.build("SupCmd", raw)
        want = {s: v for s, v in phys_of("SupCmd", data).items() if s not in ("Crc", "AliveCounter")}
        feed(fid, data, "Accepted", "SupCmd", want)
    fid, data = fb.build("SupCmd", {"Command": 1, "CommandSeq": 3})
    feed(fid, data, "Accepted", "SupCmd", {"Command": 1, "CommandSeq": 3})
    feed(fid, data, "Repeated")
    fid, data = fb.build("SupCmd", {"Command": 9})
    feed(fid, data, "OutOfRange")
    fid, data = fb.build("SupCmd", {"Command": 2}, corrupt_crc=True)
    feed(fid, data, "BadCrc")
    flags = ["HeartbeatLost", "NavFresh", "ConfigValid", "MissionValid"]
    for k in range(7):
        raw = {"ArmState": k % 5, "AnsweredCommand": (k + 2) % 5, "Refusal": k,
               "AnsweredSeq": rng.randint(0, 255), "HeartbeatAge": rng.randint(0, 255)}
        raw.update({f: rng.randint(0, 1) for f in flags})
        fid, data = fb.build("CtrlArm", raw)
        want = {s: v for s, v in phys_of("CtrlArm", data).items() if s not in ("Crc", "AliveCounter")}
        feed(fid, data, "Accepted", "CtrlArm", want)
    for bad in ({"ArmState": 5}, {"AnsweredCommand": 5}, {"Refusal": 7}):
        fid, data = fb.build("CtrlArm", bad)
        feed(fid, data, "OutOfRange")
    feed(0x7FF, bytes(8), "NotHandled")

    stdin = "".join(f"{fid:03X} {data.hex().upper()}\n" for fid, data in lines)
    out = subprocess.run([vectors, "decode"], input=stdin, check=True, capture_output=True,
                         text=True).stdout.splitlines()
    pos = 0
    groups = 0
    for i, (status, group, values) in enumerate(expect):
        if pos >= len(out) or not out[pos].startswith("status "):
            fail(f"decode line {i}: no status line")
            return
        got_status = out[pos].split()[1]
        pos += 1
        if got_status != status:
            fail(f"decode line {i} ({lines[i][0]:03X} {lines[i][1].hex()}): status {got_status}, expected {status}")
        got_group = None
        if pos < len(out) and not out[pos].startswith("status "):
            parts = out[pos].split()
            got_group = (parts[0], dict(kv.split("=", 1) for kv in parts[1:]))
            pos += 1
        if group is None:
            if got_group is not None:
                fail(f"decode line {i}: unexpected {got_group[0]}")
            continue
        if got_group is None or got_group[0] != group:
            fail(f"decode line {i}: expected a complete {group}, got {got_group and got_group[0]}")
            continue
        groups += 1
        for sig, want in values.items():
            if sig not in got_group[1]:
                fail(f"{group}: decoder does not report {sig}")
                continue
            got = Decimal(got_group[1][sig])
            tol = abs(Decimal(want)) * Decimal("1e-15") + Decimal("1e-12")
            if abs(got - Decimal(want)) > tol:
                fail(f"{group}.{sig}: decoder {got}, DBC {want}")
    print(f"DBC -> decoder: {len(lines)} frames, {groups} complete groups compared")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dbc", required=True, help="the CAN database, firmware/protocol/auv.dbc")
    ap.add_argument("--vectors", required=True, help="path of the auv-dbc-vectors program")
    args = ap.parse_args()
    db = load_db(args.dbc)
    static_checks(db)
    check_encoder(db, args.vectors)
    check_decoder(db, args.vectors)
    if FAILURES:
        print(f"dbc_check: {len(FAILURES)} failure(s)")
        return 1
    print("dbc_check: codec and DBC agree")
    return 0


if __name__ == "__main__":
    sys.exit(main())
