#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Checks the results of tools/hil-run.sh on the host.

  hil_compare.py lockstep --ref DIR --hil DIR
      Every case of DIR/results.json of the in-process run (auv-sim --json, CSVs beside it) must
      have the same JSON line, character for character, in the HIL run's results.json, and the
      same CSV, byte for byte, except the controller's columns (z1_, z2_, z3_, sigma_, U_;
      docs/usage.md "Observer columns"), which auv-plant cannot see and writes as nan. Prints
      one line per case.

  hil_compare.py csv REF HIL
      The same CSV comparison for two files (exit 0 same, 1 different).

  hil_compare.py realtime --hil DIR [--max-missed N] [--max-missed-by-controller M]
      Prints each realtime case's missed deadlines and latency (median, p99, max); fails if a
      case missed more than N deadlines (default 0), or more than M (default 0) of them were the
      controller's (no answer within one period of the sample's actual send; the others come
      from the plant sending late, i.e. this machine or its VM stalling).

Exit 0 pass, 1 fail, 2 usage, 77 the HIL run left no results (it was skipped).
"""
import argparse
import json
import os
import sys


def load_lines(path):
    with open(path) as f:
        lines = [line.rstrip("\n") for line in f if line.strip()]
    return {case_key(json.loads(line)): line for line in lines}


def case_key(obj):
    return f"{obj['scenario']}_{obj['controller']}_{obj['scalar']}"


# The columns only the in-process run knows (the controller's state); auv-plant writes nan.
CONTROLLER_COLUMNS = ("z1_", "z2_", "z3_", "sigma_", "U_")


def same_plant_csv(ref_path, hil_path):
    """Byte for byte equal, once the controller's columns are dropped from both."""
    if not os.path.exists(hil_path):
        return False

    def plant_side(path):
        with open(path) as f:
            lines = f.read().split("\n")
        keep = [i for i, name in enumerate(lines[0].split(",")) if not name.startswith(CONTROLLER_COLUMNS)]
        return [",".join(cells[i] for i in keep if i < len(cells))
                for cells in (line.split(",") for line in lines)]
    return plant_side(ref_path) == plant_side(hil_path)


def lockstep(args):
    ref_json = os.path.join(args.ref, "results.json")
    hil_json = os.path.join(args.hil, "results.json")
    if not os.path.exists(hil_json):
        print(f"SKIP: {hil_json} does not exist (the HIL run did not happen)")
        return 77
    ref, hil = load_lines(ref_json), load_lines(hil_json)
    if not ref:
        print(f"FAIL: {ref_json} holds no case")
        return 1
    failed = 0
    for key, line in sorted(ref.items()):
        got = hil.get(key)
        json_same = got == line
        csv_ref = os.path.join(args.ref, key + ".csv")
        csv_hil = os.path.join(args.hil, key + ".csv")
        csv_same = same_plant_csv(csv_ref, csv_hil)
        ok = json_same and csv_same
        failed += not ok
        figures = json.loads(line)
        print(f"{'ok  ' if ok else 'FAIL'} {key}: JSON {'identical' if json_same else 'DIFFERENT'}, "
              f"CSV {'identical' if csv_same else 'DIFFERENT'} ({os.path.getsize(csv_ref)} bytes); "
              f"max_m {figures['max_m']}, avg_m {figures['avg_m']}, converge_s {figures['converge_s']}")
        if not json_same:
            print(f"     in-process: {line}\n     over vcan:  {got}")
    for key in sorted(set(hil) - set(ref)):
        print(f"note {key}: only in the HIL run")
    return 1 if failed else 0


def realtime(args):
    hil_json = os.path.join(args.hil, "results.json")
    if not os.path.exists(hil_json):
        print(f"SKIP: {hil_json} does not exist (the HIL run did not happen)")
        return 77
    with open(hil_json) as f:
        cases = [json.loads(line) for line in f if line.strip()]
    if not cases:
        print(f"FAIL: {hil_json} holds no case (a program failed: see the logs beside it)")
        return 1
    failed = 0
    for c in cases:
        if c.get("mode") != "realtime":
            print(f"FAIL {case_key(c)}: not a realtime result")
            failed += 1
            continue
        ok = (c["missed_deadlines"] <= args.max_missed
              and c["missed_by_controller"] <= args.max_missed_by_controller)
        failed += not ok
        print(f"{'ok  ' if ok else 'FAIL'} {case_key(c)}: {c['rate_hz']:g} Hz, {c['samples']} samples, "
              f"{c['missed_deadlines']} missed deadlines (allowed {args.max_missed}), "
              f"{c['missed_by_controller']} of them the controller's (allowed "
              f"{args.max_missed_by_controller}); latency median {c['latency_median_us']:.0f} us, "
              f"p99 {c['latency_p99_us']:.0f} us, max {c['latency_max_us']:.0f} us "
              f"({c['latency_stamps']} stamps); samples sent up to {c['release_late_max_us']:.0f} us "
              f"late; avg_m {c['avg_m']}")
        if c["missed_deadlines"] > 0:
            print(f"WARNING {case_key(c)}: {c['missed_deadlines']} missed deadline(s) at "
                  f"{c['rate_hz']:g} Hz (see {case_key(c)}.latency.csv)")
    return 1 if failed else 0


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="cmd", required=True)
    a = sub.add_parser("lockstep", help="compare a lockstep HIL run with the in-process run")
    a.add_argument("--ref", required=True, metavar="DIR", help="results of the in-process run")
    a.add_argument("--hil", required=True, metavar="DIR", help="results of the HIL run")
    b = sub.add_parser("realtime", help="check the deadlines and latency of a realtime run")
    b.add_argument("--hil", required=True, metavar="DIR", help="results of the HIL run")
    b.add_argument("--max-missed", type=int, default=0, metavar="N",
                   help="missed deadlines allowed per case (default 0)")
    b.add_argument("--max-missed-by-controller", type=int, default=0, metavar="M",
                   help="of those, how many may be the controller's (default 0)")
    c = sub.add_parser("csv", help="compare two CSVs as lockstep does")
    c.add_argument("ref", help="the in-process run's CSV")
    c.add_argument("hil", help="auv-plant's CSV")
    args = p.parse_args()
    if args.cmd == "csv":
        return 0 if same_plant_csv(args.ref, args.hil) else 1
    return lockstep(args) if args.cmd == "lockstep" else realtime(args)


if __name__ == "__main__":
    sys.exit(main())
