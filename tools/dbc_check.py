#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Proves that firmware/protocol/auv.dbc and our C++ codec (core/protocol) describe the same bus.

  dbc_check.py --dbc firmware/protocol/auv.dbc --vectors build/.../auv-dbc-vectors

1. Static rules on the DBC: DBName set, 8-byte standard frames (VFrameFormat StandardCAN),
   Intel byte order, E2E header (Crc 0|8, AliveCounter 8|4), no overlapping signals (per
   multiplexer value in a multiplexed message), cycle time and rate group set (cycle time 0 only
   for GenMsgSendType Event), E2EDataID unique and equal to 0xA000 | id, ranges representable in
   the raw bits (binary32 signals: in the float range), GenSigStartValue defined, a comment on
   every signal, thruster commands in %. The message table proto::kMessages (`auv-dbc-vectors
   catalogue`) must name the DBC's messages with their id, data id, cycle time and rate group,
   and each value table must name exactly the values of its C++ enum (ENUM_TABLES, parsed from
   the headers in core/include/auv/core).
2. Our encoder -> DBC: every frame `auv-dbc-vectors encode` prints is decoded with canmatrix; each
   signal must equal the physical input within half an LSB (a binary32 signal: bit for bit), the
   CRC must equal an independent CRC-8 SAE J1850 over [data id low, data id high, bytes 1..7],
   the counter must run 0..14. A mission's data frames, put together, must give the payload whose
   CRC-32 (zlib's, independent of ours) the header states.
3. DBC -> our decoder: frames built with canmatrix (plus the CRC computed here) are fed to
   `auv-dbc-vectors decode`; the values it reports must equal canmatrix's own decode, and the bad
   frames among them (CRC, length, counter, range, sample mismatch, reserved bits, unknown frame
   kind, duplicates, a wrong CRC-32) must be rejected as expected. Mission transfers are built from
   the DBC's MisData signals with zlib's CRC-32: the receiver must hand back the same payload.

Exit 0 pass, 1 fail, 77 skip (canmatrix not importable: the reason is printed), 2 usage.
"""
import argparse
import logging
import random
import re
import struct
import subprocess
import sys
import zlib
from decimal import Decimal
from pathlib import Path

from e2e_ref import e2e_crc

HEADERS = Path(__file__).resolve().parent.parent / "core" / "include" / "auv" / "core"
# (message, signal, header, enum[, enum merged in]): the value table must be the enum's values.
ENUM_TABLES = [
    ("SupCmd", "Command", "protocol_sup.hpp", ["SupCommand"]),
    ("CtrlStatus", "Mode", "protocol.hpp", ["Mode"]),
    ("CtrlArm", "ArmState", "protocol_sup.hpp", ["ArmState"]),
    ("CtrlArm", "AnsweredCommand", "protocol_sup.hpp", ["SupCommand"]),
    ("CtrlArm", "Refusal", "protocol_sup.hpp", ["ArmRefusal"]),
    ("MisData", "FrameKind", "mission_transfer.hpp", ["FrameKind"]),
    ("MisAck", "Status", "mission_transfer.hpp", ["AckStatus"]),
    ("MisAck", "Code", ("mission.hpp", "mission_transfer.hpp"), ["MissionError", "TransferError"]),
    ("ParamReq", "Op", "param_protocol.hpp", ["ParamOp"]),
    ("ParamAck", "Reason", "param_protocol.hpp", ["ParamReason"]),
]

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


def load_db(path):
    dbs = canmatrix.formats.loadp(path)
    if len(dbs) != 1:
        fail(f"expected one matrix in {path}, got {len(dbs)}")
    return next(iter(dbs.values()))


def data_id(db, frame):
    v = frame.attribute("E2EDataID", db)
    return int(v) if v is not None else None


def enum_values(text, enum):
    """{value: name} of `enum class <enum> : std::uint8_t { A = 0, ... }` in a header."""
    m = re.search(r"enum class %s : std::uint8_t \{(.*?)\};" % enum, text, re.S)
    if not m:
        return {}
    body = re.sub(r"//[^\n]*", "", m.group(1))
    return {int(v): n for n, v in re.findall(r"(\w+)\s*=\s*(\d+)", body)}


def check_enum_tables(db):
    frames = {fr.name: fr for fr in db.frames}
    for msg, sig, headers, enums in ENUM_TABLES:
        headers = headers if isinstance(headers, tuple) else (headers,)
        text = "".join((HEADERS / h).read_text() for h in headers)
        want = {}
        for e in enums:
            vals = enum_values(text, e)
            if not vals:
                fail(f"enum {e} not found in {', '.join(headers)}")
            for v, n in vals.items():
                want.setdefault(v, n)  # a second enum's None = 0 is the first one's
        fr = frames.get(msg)
        s = fr.signal_by_name(sig) if fr else None
        if s is None:
            fail(f"{msg}.{sig}: not in the DBC")
            continue
        table = {int(k): str(v) for k, v in s.values.items()}
        if table != want:
            fail(f"{msg}.{sig}: value table {table} differs from {'/'.join(enums)} {want}")
        if int(s.max) != max(want):
            fail(f"{msg}.{sig}: max {s.max}, the enum's largest value is {max(want)}")


def check_catalogue(db, vectors):
    out = subprocess.run([vectors, "catalogue"], check=True, capture_output=True, text=True).stdout
    by_id = {fr.arbitration_id.id: fr for fr in db.frames}
    seen = set()
    for line in out.splitlines():
        name, fid, did, cycle, group = line.split()
        fid, did, cycle = int(fid, 16), int(did, 16), int(cycle)
        fr = by_id.get(fid)
        if fr is None:
            fail(f"kMessages: {name} 0x{fid:X} is not in the DBC")
            continue
        seen.add(fid)
        got = (fr.name, data_id(db, fr), int(fr.cycle_time or 0), fr.attribute("AuvRateGroup", db))
        if got != (name, did, cycle, group):
            fail(f"kMessages: {(name, hex(did), cycle, group)} != DBC {(got[0], hex(got[1] or 0), got[2], got[3])}")
    for fid in sorted(set(by_id) - seen):
        fail(f"DBC message {by_id[fid].name} 0x{fid:X} is not in kMessages")
    print(f"catalogue: {len(seen)} messages of kMessages agree with the DBC")


def active_signals(fr, mux):
    """The signals of fr present in a frame whose multiplexer value is mux (all when fr is not
    multiplexed)."""
    return [s for s in fr.signals if s.multiplex in (None, "Multiplexor") or s.multiplex == mux]


def mux_values(fr):
    vals = {s.multiplex for s in fr.signals if s.multiplex not in (None, "Multiplexor")}
    return sorted(vals) if vals else [None]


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
        event = fr.attribute("GenMsgSendType", db) == "Event"
        if event and fr.cycle_time:
            fail(f"{name}: an Event message with GenMsgCycleTime {fr.cycle_time}")
        if not event and not fr.cycle_time:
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
        for mux in mux_values(fr):
            used = [None] * 64
            for s in active_signals(fr, mux):
                for bit in range(s.start_bit, s.start_bit + s.size):
                    if bit >= 64:
                        fail(f"{name}.{s.name}: beyond 64 bits")
                    elif used[bit]:
                        fail(f"{name}.{s.name}: overlaps {used[bit]} at bit {bit}")
                        break
                    else:
                        used[bit] = s.name
        for s in fr.signals:
            if not (s.comment or "").strip():
                fail(f"{name}.{s.name}: no comment")
            if s.name.startswith("Thr") and s.unit != "%":
                fail(f"{name}.{s.name}: unit '{s.unit}', thruster commands are in %")
            if not s.is_little_endian:
                fail(f"{name}.{s.name}: not Intel byte order")
            if s.is_float:
                if s.size != 32 or max(abs(s.min), abs(s.max)) > Decimal("3.4028234663852886E+38"):
                    fail(f"{name}.{s.name}: a binary32 signal must be 32 bits within +-FLT_MAX")
                continue
            lo_raw = -(1 << (s.size - 1)) if s.is_signed else 0
            hi_raw = (1 << (s.size - 1)) - 1 if s.is_signed else (1 << s.size) - 1
            lo = s.offset + s.factor * lo_raw
            hi = s.offset + s.factor * hi_raw
            if s.min < lo or s.max > hi:
                fail(f"{name}.{s.name}: range [{s.min}, {s.max}] not representable in [{lo}, {hi}]")
    check_enum_tables(db)
    print(f"static: {len(db.frames)} frames checked")


def decode_value(sig, raw_bytes, fr):
    return fr.decode(bytearray(raw_bytes))[sig].phys_value


def check_encoder(db, vectors):
    out = subprocess.run([vectors, "encode"], check=True, capture_output=True, text=True).stdout
    by_id = {fr.arbitration_id.id: fr for fr in db.frames}
    counters = {}
    covered = set()
    mission = {"header": None, "data": {}, "checked": 0}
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
        missing = set(decoded) - set(values)  # a multiplexed frame: the signals of its kind
        if missing:
            fail(f"{name}: vector does not state {sorted(missing)}")
        for sig_name, text in values.items():
            if sig_name not in decoded:
                fail(f"{name}: codec sets {sig_name}, unknown to the DBC")
                continue
            sig = fr.signal_by_name(sig_name)
            got = decoded[sig_name].phys_value
            want = Decimal(text)
            if sig.is_float:
                # raw: canmatrix's phys_value is raw * factor + offset, which loses the sign of -0
                got = decoded[sig_name].raw_value
                if sig.factor != 1 or sig.offset != 0:
                    fail(f"{name}.{sig_name}: a binary32 signal must have factor 1, offset 0")
                if struct.pack("<f", float(got)) != struct.pack("<f", float(want)):
                    fail(f"{name}.{sig_name}: DBC decodes {got}, codec input was {want} (binary32)")
                covered.add((name, sig_name))
                continue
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
        if name == "MisData":
            mission_crc_check(mission, {k: int(v.raw_value) for k, v in decoded.items()})
    mission_crc_check(mission, None)
    if mission["checked"] == 0:
        fail("the encoder vectors hold no complete mission transfer")
    untested = {(fr.name, s.name) for fr in db.frames for s in fr.signals} - covered
    if untested:
        fail(f"signals never produced by the encoder vectors: {sorted(untested)}")
    print(f"encoder -> DBC: {n} frames compared")


def mission_payload(header, data):
    """The payload of a transfer from its DataPayload values ({index: 40-bit number})."""
    return b"".join(data[i].to_bytes(5, "little") for i in range(8 * header["HeaderSegmentCount"]))


def mission_crc32(mission_id, count, payload):
    """The header's CRC-32 (IEEE 802.3; zlib's) over [mission id, count, payload]."""
    return zlib.crc32(bytes([mission_id, count]) + payload) & 0xFFFFFFFF


def mission_crc_check(state, raw):
    """Follows a MisData stream; at a Start frame, a new header or the end (raw None), the data
    frames since the header must complete a payload whose CRC-32 is the header's."""
    kind = raw["FrameKind"] if raw else None
    if kind == 1:
        state["data"][raw["DataFrameIndex"]] = raw["DataPayload"]
        return
    h = state["header"]
    if h is not None:
        if len(state["data"]) != 8 * h["HeaderSegmentCount"]:
            fail(f"mission {h['HeaderMissionId']}: {len(state['data'])} data frames for {h['HeaderSegmentCount']} segments")
        else:
            crc = mission_crc32(h["HeaderMissionId"], h["HeaderSegmentCount"], mission_payload(h, state["data"]))
            if crc != h["HeaderPayloadCrc32"]:
                fail(f"mission {h['HeaderMissionId']}: header CRC-32 0x{h['HeaderPayloadCrc32']:08X}, payload's 0x{crc:08X}")
            state["checked"] += 1
    state["header"], state["data"] = (raw if kind == 0 else None), {}


class FrameBuilder:
    """Builds frames with canmatrix from raw values and protects them with our E2E rule."""

    def __init__(self, db):
        self.db = db
        self.by_name = {fr.name: fr for fr in db.frames}
        self.counters = {}

    def build(self, name, raw, counter=None, corrupt_crc=False, byte1_high=0):
        """raw: signal name -> raw integer (missing signals are 0; a binary32 signal: its bits).
        byte1_high: bits 4..7 of byte 1 where the message has no signal (reserved)."""
        fr = self.by_name[name]
        if counter is None:
            counter = self.counters.get(name, -1) + 1
            counter %= 15
        self.counters[name] = counter
        # canmatrix 0.9.5: Frame.encode() packs raw values; the DBC's scaling is applied here,
        # physical -> raw through Signal.phys2raw(), so that the DBC factors are exercised.
        raw_out = {}
        mux = next((s for s in fr.signals if s.multiplex == "Multiplexor"), None)
        for s in active_signals(fr, raw.get(mux.name, 0) if mux else None):
            r = raw.get(s.name, 0)
            if s.is_float:  # raw: the binary32 bits
                raw_out[s.name] = struct.unpack("<f", struct.pack("<I", r))[0]
                continue
            phys = s.offset + s.factor * Decimal(r)
            raw_out[s.name] = s.phys2raw(phys)
            if raw_out[s.name] != r:
                fail(f"{name}.{s.name}: DBC phys2raw({phys}) = {raw_out[s.name]}, expected {r}")
        raw_out["AliveCounter"] = counter
        raw_out["Crc"] = 0
        data = bytearray(fr.encode(raw_out))
        data[1] |= byte1_high << 4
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
        """canmatrix's values; a binary32 signal's as a float (its phys_value drops -0's sign)."""
        fr = fb.by_name[name]
        return {k: float(v.raw_value) if fr.signal_by_name(k).is_float else v.phys_value
                for k, v in fr.decode(bytearray(data)).items()}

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
    # Mission transfer (MisData, controller side), built from the DBC's signals with zlib's CRC-32.
    def records(segments):
        """40-byte records: (kind, [(offset, size, signed, value)]) each (docs/missions.md)."""
        out = b""
        for kind, fields in segments:
            rec = bytearray(40)
            rec[0] = kind
            for off, size, signed, v in fields:
                rec[off:off + size] = v.to_bytes(size, "little", signed=signed)
            out += bytes(rec)
        return out

    def transfer(mission_id, payload, order=None, count=None, crc=None):
        """Header and data frames of a transfer, data in the order given (default 0..n-1)."""
        count = len(payload) // 40 if count is None else count
        crc = mission_crc32(mission_id, count, payload) if crc is None else crc
        out = [fb.build("MisData", {"FrameKind": 0, "HeaderMissionId": mission_id,
                                    "HeaderSegmentCount": count, "HeaderPayloadCrc32": crc})]
        n = len(payload) // 5
        for i in (order if order is not None else range(n)):
            chunk = int.from_bytes(payload[5 * i:5 * i + 5], "little")
            out.append(fb.build("MisData", {"FrameKind": 1, "DataFrameIndex": i, "DataPayload": chunk}))
        return out

    hold = (0, [(1, 4, True, -48639), (5, 4, True, 150000), (9, 4, True, 33601), (13, 2, True, 300),
                (15, 4, True, 2006), (19, 4, False, 5000)])
    line = (1, [(1, 4, True, 50000), (5, 4, True, 150000), (9, 4, True, 50000), (13, 2, True, 300),
                (15, 4, True, 3000), (19, 2, False, 10000), (21, 2, False, 2000), (23, 2, False, 0),
                (25, 2, False, 3041)])
    helix = (2, [(1, 4, True, 50000), (5, 4, True, 50000), (9, 4, True, 100000), (13, 2, True, -300),
                 (15, 4, True, -2147483648), (19, 4, False, 4294967295), (23, 4, True, 50000),
                 (27, 4, True, 30000000), (31, 4, True, -50000000), (35, 4, True, 2147483647)])
    payload = records([hold, line, helix])
    n = len(payload) // 5
    order = list(range(n - 1))
    rng.shuffle(order)
    frames = transfer(7, payload, order + [n - 1])
    for k, (fid, data) in enumerate(frames):
        if k == len(frames) - 1:
            feed(fid, data, "Accepted", "Mission", {"MissionId": 7, "SegmentCount": 3, "Payload": payload.hex().upper()})
        else:
            feed(fid, data, "Accepted")
        if k == 5:
            feed(fid, data, "Duplicate")  # the same frame again: held already
    fid, data = fb.build("MisData", {"FrameKind": 1, "DataFrameIndex": 0, "DataPayload": 1})
    feed(fid, data, "Dropped")  # no transfer in progress
    fid, data = fb.build("MisData", {"FrameKind": 2, "StartMissionId": 7, "StartStep": 4294967295})
    feed(fid, data, "Accepted", "MisStart", {"StartMissionId": 7, "StartStep": 4294967295})
    fid, data = fb.build("MisData", {"FrameKind": 2, "StartMissionId": 7, "StartStep": 40, "StartReserved": 1})
    feed(fid, data, "Dropped")
    fid, data = fb.build("MisData", {"FrameKind": 2, "StartMissionId": 7}, corrupt_crc=True)
    feed(fid, data, "Dropped")
    fid, data = fb.build("MisData", {"FrameKind": 2, "StartMissionId": 7})
    feed(fid, data[:6], "Dropped")
    fid, data = fb.build("MisData", {"FrameKind": 2, "StartMissionId": 7}, counter=15)
    feed(fid, data, "Dropped")
    fid, data = fb.build("MisData", {"FrameKind": 3})
    feed(fid, data, "Dropped")  # no such frame kind
    # A lost frame asked for again, then sent: the mission completes.
    one = records([hold])
    frames = transfer(9, one, [0, 1, 2, 4, 5, 6, 7])
    for k, (fid, data) in enumerate(frames):
        last = k == len(frames) - 1
        feed(fid, data, "Accepted", "MisAnswer" if last else None,
             {"MissionId": 9, "Status": 2, "Code": 0, "Frame": 3} if last else None)
    fid, data = fb.build("MisData", {"FrameKind": 1, "DataFrameIndex": 8, "DataPayload": 0})
    feed(fid, data, "Dropped")  # index beyond the transfer's 8 frames
    fid, data = transfer(9, one, [3])[1]
    feed(fid, data, "Accepted", "Mission", {"MissionId": 9, "SegmentCount": 1, "Payload": one.hex().upper()})
    # A wrong CRC-32, a record with an unused byte set, segment counts 0 and 17: rejected.
    frames = transfer(11, one, crc=mission_crc32(11, 1, one) ^ 1)
    for k, (fid, data) in enumerate(frames):
        last = k == len(frames) - 1
        feed(fid, data, "Accepted", "MisAnswer" if last else None,
             {"MissionId": 11, "Status": 1, "Code": 64} if last else None)
    bad = bytearray(records([hold, hold]))
    bad[40 + 30] = 1
    frames = transfer(12, bytes(bad))
    for k, (fid, data) in enumerate(frames):
        last = k == len(frames) - 1
        feed(fid, data, "Accepted", "MisAnswer" if last else None,
             {"MissionId": 12, "Status": 1, "Code": 66, "Frame": 1} if last else None)
    for count, code in ((0, 1), (17, 2)):
        fid, data = transfer(13, b"", count=count, crc=0)[0]
        feed(fid, data, "Accepted", "MisAnswer", {"MissionId": 13, "Status": 1, "Code": code})
    # The controller's answers (MisAck, supervisor side).
    for k in range(6):
        raw = {"MissionId": rng.randint(0, 255), "Status": k % 4, "Code": rng.choice([0, 1, 16, 64, 67]),
               "Frame": rng.randint(0, 65535)}
        fid, data = fb.build("MisAck", raw)
        want = {s: v for s, v in phys_of("MisAck", data).items() if s not in ("Crc", "AliveCounter", "Reserved")}
        feed(fid, data, "Accepted", "MisAck", want)
    for bad, high in (({"Status": 4}, 0), ({"Reserved": 1}, 0), ({}, 1)):
        fid, data = fb.build("MisAck", bad, byte1_high=high)
        feed(fid, data, "Dropped")
    fid, data = fb.build("MisAck", {"Status": 0}, corrupt_crc=True)
    feed(fid, data, "Dropped")
    # Parameters: requests (controller side) and answers (supervisor side); Value is binary32.
    floats = [0, 0x80000000, 0x00000001, 0x3A83126F, 0x3F800000, 0x7F7FFFFF, 0xFF7FFFFF, 0x3F93B13B,
              0xC47A0000, 0x007FFFFF]
    for k, bits in enumerate(floats):
        fid, data = fb.build("ParamReq", {"Op": k % 5, "Key": rng.randint(0, 65535), "Value": bits})
        want = {s: v for s, v in phys_of("ParamReq", data).items() if s not in ("Crc", "AliveCounter")}
        feed(fid, data, "Accepted", "ParamReq", want)
    fid, data = fb.build("ParamReq", {"Op": 9, "Key": 3})
    feed(fid, data, "Accepted", "ParamReq", {"Op": 9, "Key": 3, "Value": 0})  # the server answers BadRequest
    feed(fid, data, "Repeated")
    fid, data = fb.build("ParamReq", {"Op": 0}, corrupt_crc=True)
    feed(fid, data, "BadCrc")
    fid, data = fb.build("ParamReq", {"Op": 0})
    feed(fid, data[:7], "WrongLength")
    for k in range(11):
        fid, data = fb.build("ParamAck", {"Reason": k, "Key": rng.randint(0, 65535), "Value": floats[k % len(floats)]})
        want = {s: v for s, v in phys_of("ParamAck", data).items() if s not in ("Crc", "AliveCounter")}
        feed(fid, data, "Accepted", "ParamAck", want)
    fid, data = fb.build("ParamAck", {"Reason": 11})
    feed(fid, data, "OutOfRange")
    # Telemetry sets: 15 frames sharing their alive counter; a bad frame leaves its set incomplete.
    tlm = [f"Tlm{c}{p}" for c in ("X", "Y", "Z", "Theta", "Psi") for p in "ABC"]
    for k in range(4):
        index = rng.randint(0, 65535)
        want = {}
        for j, n in enumerate(tlm):
            if n.endswith("A"):
                raw = {"Ref": rng.randint(-2147483647, 2147483647), "Z2": rng.randint(-32767, 32767)}
            elif n.endswith("B"):
                raw = {"Z1": rng.randint(-2147483647, 2147483647), "Z3": rng.randint(-32767, 32767)}
            else:
                raw = {"Sigma": rng.choice([-32768, rng.randint(-32767, 32767)]), "U": rng.randint(-32767, 32767),
                       "SampleIndex": index}
            if k == 1 and n == "TlmYB":
                fid, data = fb.build(n, raw, corrupt_crc=True)
                feed(fid, data, "Rejected")
                continue
            if k == 2 and n == "TlmZC":
                fid, data = fb.build(n, dict(raw, SampleIndex=index ^ 1))
                feed(fid, data, "Rejected")  # not the sample of the set's other parts C
                continue
            fid, data = fb.build(n, raw)
            want.update({f"{n}.{s}": v for s, v in phys_of(n, data).items() if s not in ("Crc", "AliveCounter")})
            last = j == len(tlm) - 1 and k in (0, 3)
            feed(fid, data, "Accepted", "TlmSet" if last else None, want if last else None)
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
            if sig == "Payload":
                if got_group[1][sig] != want:
                    fail(f"{group}.Payload: decoder {got_group[1][sig]}, sent {want}")
                continue
            if isinstance(want, float):  # binary32: bit for bit
                if struct.pack("<f", float(got_group[1][sig])) != struct.pack("<f", want):
                    fail(f"{group}.{sig}: decoder {got_group[1][sig]}, DBC {want!r}")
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
    check_catalogue(db, args.vectors)
    check_encoder(db, args.vectors)
    check_decoder(db, args.vectors)
    if FAILURES:
        print(f"dbc_check: {len(FAILURES)} failure(s)")
        return 1
    print("dbc_check: codec and DBC agree")
    return 0


if __name__ == "__main__":
    sys.exit(main())
