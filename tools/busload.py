#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Worst-case CAN bus load of the AUV protocol, computed from the DBC.

  busload.py [--dbc firmware/protocol/auv.dbc] [--rates 20 100] [--bitrate 500000] [--markdown]
             [--check-max-load 0.5]

Frame length, classic CAN, worst-case bit stuffing (Davis, Burns, Bril, Lukkien 2007):
  standard id: bits(n) = 47 + 8n + floor((34 + 8n - 1) / 4)
  extended id: bits(n) = 67 + 8n + floor((54 + 8n - 1) / 4)
where n is the data length in bytes; 47 (67) counts SOF, arbitration, control, CRC, delimiters,
ACK, EOF and the 3-bit interframe space, and 34 (54) + 8n are the bits exposed to stuffing
(SOF through CRC). An 8-byte standard frame: 47 + 64 + 24 = 135 bits (111 without stuffing).

Messages whose AuvRateGroup is ControlRate are sent once per control period (1/rate);
the others at their GenMsgCycleTime. Only the standard library is used (no canmatrix needed).
"""
import argparse
import re
import sys
from pathlib import Path

DEFAULT_DBC = Path(__file__).resolve().parent.parent / "firmware" / "protocol" / "auv.dbc"


def frame_bits(n_bytes, extended=False):
    if extended:
        return 67 + 8 * n_bytes + (54 + 8 * n_bytes - 1) // 4
    return 47 + 8 * n_bytes + (34 + 8 * n_bytes - 1) // 4


def parse_dbc(text):
    msgs = {}
    for m in re.finditer(r"^BO_\s+(\d+)\s+(\w+)\s*:\s*(\d+)\s+(\w+)", text, re.M):
        raw_id = int(m.group(1))
        msgs[raw_id] = {
            "name": m.group(2), "dlc": int(m.group(3)), "sender": m.group(4),
            "extended": bool(raw_id & 0x80000000), "id": raw_id & 0x1FFFFFFF,
            "cycle_ms": None, "group": None,
        }
    enum_values = {}
    for m in re.finditer(r'^BA_DEF_\s+BO_\s+"(\w+)"\s+ENUM\s+(.*?);', text, re.M):
        enum_values[m.group(1)] = [v.strip().strip('"') for v in m.group(2).split(",")]
    defaults = {m.group(1): m.group(2).strip('"')
                for m in re.finditer(r'^BA_DEF_DEF_\s+"(\w+)"\s+(.*?)\s*;', text, re.M)}
    for m in re.finditer(r'^BA_\s+"(\w+)"\s+BO_\s+(\d+)\s+(.*?)\s*;', text, re.M):
        attr, raw_id, value = m.group(1), int(m.group(2)), m.group(3).strip('"')
        if raw_id not in msgs:
            continue
        if attr == "GenMsgCycleTime":
            msgs[raw_id]["cycle_ms"] = int(value)
        elif attr == "AuvRateGroup":
            names = enum_values.get(attr, [])
            msgs[raw_id]["group"] = names[int(value)] if value.isdigit() and int(value) < len(names) else value
    for msg in msgs.values():
        if msg["group"] is None:
            msg["group"] = defaults.get("AuvRateGroup", "Fixed")
        if msg["cycle_ms"] is None:
            msg["cycle_ms"] = int(defaults.get("GenMsgCycleTime", "0"))
    baud = re.search(r'^BA_\s+"Baudrate"\s+(\d+)\s*;', text, re.M)
    return list(msgs.values()), (int(baud.group(1)) if baud else None)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dbc", default=str(DEFAULT_DBC), help="CAN database (default: firmware/protocol/auv.dbc)")
    ap.add_argument("--rates", type=float, nargs="+", default=[20.0, 100.0], help="control rates, Hz")
    ap.add_argument("--bitrate", type=int, help="bit/s (default: the DBC's Baudrate, else 500000)")
    ap.add_argument("--markdown", action="store_true", help="print a Markdown table")
    ap.add_argument("--check-max-load", type=float,
                    help="exit 1 if the load at any rate exceeds this fraction (e.g. 0.5)")
    args = ap.parse_args()

    msgs, dbc_baud = parse_dbc(Path(args.dbc).read_text())
    if not msgs:
        print(f"busload: no messages in {args.dbc}", file=sys.stderr)
        return 1
    bitrate = args.bitrate or dbc_baud or 500000
    rates = args.rates

    rows = []
    totals = [0.0] * len(rates)
    for msg in sorted(msgs, key=lambda m: m["id"]):
        bits = frame_bits(msg["dlc"], msg["extended"])
        per_rate = []
        for i, rate in enumerate(rates):
            if msg["group"] == "ControlRate":
                hz = rate
            elif msg["cycle_ms"]:
                hz = 1000.0 / msg["cycle_ms"]
            else:
                hz = 0.0
            per_rate.append(hz)
            totals[i] += bits * hz
        rows.append((msg, bits, per_rate))

    sep = " | " if args.markdown else "  "
    head = ["id", "message", "dlc", "bits", "group"] + [f"Hz@{r:g}" for r in rates] + \
           [f"bit/s@{r:g}" for r in rates]
    lines = []
    for msg, bits, per_rate in rows:
        cells = [f"0x{msg['id']:03X}", msg["name"], str(msg["dlc"]), str(bits), msg["group"]]
        cells += [f"{hz:g}" for hz in per_rate]
        cells += [f"{bits * hz:.0f}" for hz in per_rate]
        lines.append(cells)
    total_cells = ["", "total", "", "", ""] + [f"{sum(p[i] for _, _, p in rows):g}" for i in range(len(rates))] + \
                  [f"{t:.0f}" for t in totals]
    lines.append(total_cells)
    widths = [max(len(head[c]), *(len(l[c]) for l in lines)) for c in range(len(head))]

    def fmt(cells):
        s = sep.join(c.ljust(w) for c, w in zip(cells, widths))
        return f"| {s} |" if args.markdown else s

    print(f"worst-case bus load, classic CAN at {bitrate} bit/s, "
          f"8-byte standard frame = {frame_bits(8)} bits (47 + 8n + floor((34 + 8n - 1)/4))")
    print(fmt(head))
    if args.markdown:
        print("|" + "|".join("-" * (w + 2) for w in widths) + "|")
    for l in lines:
        print(fmt(l))
    worst = 0.0
    for rate, t in zip(rates, totals):
        load = t / bitrate
        worst = max(worst, load)
        print(f"control rate {rate:g} Hz: {t:.0f} bit/s = {100 * load:.2f} % of {bitrate} bit/s")
    if args.check_max_load is not None and worst > args.check_max_load:
        print(f"busload: worst load {100 * worst:.2f} % exceeds {100 * args.check_max_load:.0f} %")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
