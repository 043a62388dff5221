#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Summarises a benchmark image's run: instruction counts per case.

    bench_report.py CONSOLE INSN [--json] [--check]

CONSOLE is the image's console output (its "series <name> <first> <stride> <count>" lines),
INSN the plugin's interval list (run-qemu.sh --insn-out). Prints one row per case name (series
of the same name are merged): n, min, max, mean instructions, and the WCET bound of the control
step: the maximum over every step.* case. --json prints a JSON object instead. --check exits 1
unless the console says "auv-bench: OK" and the interval count matches the image's own count.
"""
import json
import sys


def load(console_path, insn_path):
    with open(insn_path) as f:
        counts = [int(line) for line in f if line.strip()]
    cases, order, ok, declared, info = {}, [], False, None, {}
    with open(console_path, errors="replace") as f:
        for line in f:
            w = line.split()
            if not w:
                continue
            if w[0] == "series" and len(w) == 5:
                name, first, stride, n = w[1], int(w[2]), int(w[3]), int(w[4])
                vals = [counts[first + i * stride] for i in range(n)]
                if name not in cases:
                    cases[name] = []
                    order.append(name)
                cases[name].extend(vals)
            elif w[0] == "intervals":
                declared = int(w[1])
            elif line.startswith("auv-bench: OK"):
                ok = True
            elif line.startswith("info: sizeof"):
                for kv in w[2:]:
                    k, _, v = kv.partition("=")
                    info["sizeof_" + k] = int(v)
            elif line.startswith("auv-bench: scalar="):
                info["scalar"] = w[1].split("=", 1)[1]
    return counts, cases, order, ok, declared, info


def summary(cases, order):
    rows = []
    for name in order:
        v = cases[name]
        rows.append({"case": name, "n": len(v), "min": min(v), "max": max(v),
                     "mean": round(sum(v) / len(v), 1)})
    steps = [r for r in rows if r["case"].startswith("step.")]
    wcet = max(steps, key=lambda r: r["max"]) if steps else None
    return rows, wcet


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    if len(args) != 2:
        sys.exit(__doc__)
    counts, cases, order, ok, declared, info = load(args[0], args[1])
    rows, wcet = summary(cases, order)
    if "--check" in sys.argv:
        if not ok or declared != len(counts):
            print("bench_report: FAIL: image ok=%s, intervals declared %s, counted %d"
                  % (ok, declared, len(counts)))
            sys.exit(1)
    if "--json" in sys.argv:
        print(json.dumps({"info": info, "cases": rows,
                          "wcet": {"case": wcet["case"], "insns": wcet["max"]} if wcet else None}))
        return
    print("| case | n | min | max | mean |")
    print("|---|---:|---:|---:|---:|")
    for r in rows:
        print("| %s | %d | %d | %d | %.1f |" % (r["case"], r["n"], r["min"], r["max"], r["mean"]))
    if wcet:
        print("\nWCET bound of the control step (max over every step.* case): %d instructions (%s)"
              % (wcet["max"], wcet["case"]))


if __name__ == "__main__":
    main()
