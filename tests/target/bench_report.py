#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Summarises a benchmark image's run: instruction counts, and cycle estimates, per case.

    bench_report.py CONSOLE INSN [--core m4|m3] [--json] [--check]
    bench_report.py --range CASE CONSOLE

CONSOLE is the image's console output (its "series <name> <first> <stride> <count>" lines),
INSN the plugin's interval list (run-qemu.sh --insn-out): one instruction count per line, or
"INSNS CYCLES" per line when the run had --cycles m4|m3 (docs/cycles.md). Prints one row per
case name (series of the same name are merged): n, min, max, mean instructions, and with cycles
min, max, mean cycles; then the WCET bound of the control step: the maximum over every step.*
case (in instructions, and in cycles, which may be another case). --core m4|m3 names the core
the cycles are for and adds the microseconds at its clock (CLOCK_MHZ: M4F 168 MHz, M3 72 MHz)
of each case's mean and max and of the WCET bound; it needs cycles in INSN. --json prints a
JSON object instead. --check exits 1 unless the console says "auv-bench: OK" and the interval
count matches the image's own count. --range CASE prints the intervals of CASE as FIRST:COUNT,
the form run-qemu.sh --profile-intervals takes, for a case that is one series of stride 1 (the
recorded case, step.sequence), so that a profile of it never repeats the bench's layout by hand.
Bad input: one error line, exit 2.
"""
import json
import sys

# Core clock of each target's cycle estimate, MHz: the M4F at 168 MHz (e.g. STM32F4), the M3 at
# 72 MHz (e.g. STM32F1), the clocks issue 10 states the figures at.
CLOCK_MHZ = {"m4": 168.0, "m3": 72.0}


def fail(msg):
    print("bench_report: " + msg, file=sys.stderr)
    sys.exit(2)


def load_intervals(path):
    """[(insns, cycles or None)], all lines of one width."""
    rows, width = [], None
    try:
        with open(path) as f:
            for n, line in enumerate(f, 1):
                w = line.split()
                if not w:
                    continue
                if len(w) not in (1, 2) or not all(x.isdigit() for x in w):
                    fail("%s:%d: not 'INSNS' or 'INSNS CYCLES'" % (path, n))
                if width is not None and len(w) != width:
                    fail("%s:%d: %d columns after lines of %d" % (path, n, len(w), width))
                width = len(w)
                rows.append((int(w[0]), int(w[1]) if len(w) == 2 else None))
    except OSError as e:
        fail("cannot read %s: %s" % (path, e.strerror))
    return rows, width == 2


def series_of(words, console_path):
    """(name, first, stride, count) of a "series NAME FIRST STRIDE COUNT" line's words, or None
    for any other line."""
    if len(words) != 5 or words[0] != "series":
        return None
    if not all(x.isdigit() for x in words[2:]):
        fail("%s: not 'series NAME FIRST STRIDE COUNT': %s" % (console_path, " ".join(words)))
    return words[1], int(words[2]), int(words[3]), int(words[4])


def load(console_path, insn_path):
    counts, have_cycles = load_intervals(insn_path)
    cases, order, ok, declared, info = {}, [], False, None, {}
    try:
        f = open(console_path, errors="replace")
    except OSError as e:
        fail("cannot read %s: %s" % (console_path, e.strerror))
    with f:
        for line in f:
            w = line.split()
            if not w:
                continue
            sr = series_of(w, console_path)
            if sr is not None:
                name, first, stride, n = sr
                idx = [first + i * stride for i in range(n)]
                if idx and idx[-1] >= len(counts):
                    fail("series %s needs interval %d, %s has %d" % (name, idx[-1], insn_path,
                                                                      len(counts)))
                if name not in cases:
                    cases[name] = []
                    order.append(name)
                cases[name].extend(counts[i] for i in idx)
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
    return counts, have_cycles, cases, order, ok, declared, info


def series_range(console_path, case):
    """FIRST:COUNT of the one stride-1 series named case in the console."""
    found = []
    try:
        with open(console_path, errors="replace") as f:
            for line in f:
                sr = series_of(line.split(), console_path)
                if sr is not None and sr[0] == case:
                    found.append(sr[1:])
    except OSError as e:
        fail("cannot read %s: %s" % (console_path, e.strerror))
    if len(found) != 1:
        fail("--range %s: %s has %d series of that name, not one" % (case, console_path, len(found)))
    first, stride, count = found[0]
    if stride != 1 or count < 1:
        fail("--range %s: the series has stride %d and %d intervals, not consecutive ones"
             % (case, stride, count))
    return "%d:%d" % (first, count)


def us(cycles, mhz):
    return round(cycles / mhz, 2)


def summary(cases, order, have_cycles, mhz):
    rows = []
    for name in order:
        v = [x[0] for x in cases[name]]
        r = {"case": name, "n": len(v), "min": min(v), "max": max(v),
             "mean": round(sum(v) / len(v), 1)}
        if have_cycles:
            c = [x[1] for x in cases[name]]
            r.update({"cycles_min": min(c), "cycles_max": max(c),
                      "cycles_mean": round(sum(c) / len(c), 1)})
            if mhz:
                r.update({"us_mean": us(r["cycles_mean"], mhz), "us_max": us(r["cycles_max"], mhz)})
        rows.append(r)
    steps = [r for r in rows if r["case"].startswith("step.")]
    wcet = None
    if steps:
        w = max(steps, key=lambda r: r["max"])
        wcet = {"case": w["case"], "insns": w["max"]}
        if have_cycles:
            wc = max(steps, key=lambda r: r["cycles_max"])
            wcet.update({"cycles_case": wc["case"], "cycles": wc["cycles_max"]})
            if mhz:
                wcet.update({"us": us(wc["cycles_max"], mhz), "clock_mhz": mhz})
    return rows, wcet


def main():
    argv = sys.argv[1:]
    if any(a in ("-h", "--help") for a in argv):
        print(__doc__.strip())
        return
    if "--range" in argv:
        i = argv.index("--range")
        rest = argv[:i] + argv[i + 2:]
        if i + 1 >= len(argv) or len(rest) != 1 or rest[0].startswith("--"):
            fail("usage: bench_report.py --range CASE CONSOLE")
        print(series_range(rest[0], argv[i + 1]))
        return
    core = None
    if "--core" in argv:
        i = argv.index("--core")
        if i + 1 >= len(argv) or argv[i + 1] not in CLOCK_MHZ:
            fail("--core needs m4 or m3")
        core = argv[i + 1]
        del argv[i:i + 2]
    unknown = [a for a in argv if a.startswith("--") and a not in ("--json", "--check")]
    if unknown:
        fail("unknown option %s" % unknown[0])
    args = [a for a in argv if not a.startswith("--")]
    if len(args) != 2:
        fail("usage: bench_report.py CONSOLE INSN [--core m4|m3] [--json] [--check]")
    counts, have_cycles, cases, order, ok, declared, info = load(args[0], args[1])
    if core and not have_cycles:
        fail("--core %s: %s has no cycles (run with run-qemu.sh --cycles %s)" % (core, args[1], core))
    mhz = CLOCK_MHZ[core] if core else None
    rows, wcet = summary(cases, order, have_cycles, mhz)
    if "--check" in argv:
        if not ok or declared != len(counts):
            print("bench_report: FAIL: image ok=%s, intervals declared %s, counted %d"
                  % (ok, declared, len(counts)))
            sys.exit(1)
    if "--json" in argv:
        out = {"info": info, "cases": rows, "wcet": wcet}
        if have_cycles:
            out["cycles"] = {"core": core, "clock_mhz": mhz}
        print(json.dumps(out))
        return
    head = "| case | n | min | max | mean |"
    rule = "|---|---:|---:|---:|---:|"
    if have_cycles:
        head += " cycles min | cycles max | cycles mean |"
        rule += "---:|---:|---:|"
        if mhz:
            head += " µs mean | µs max |"
            rule += "---:|---:|"
    print(head)
    print(rule)
    for r in rows:
        line = "| %s | %d | %d | %d | %.1f |" % (r["case"], r["n"], r["min"], r["max"], r["mean"])
        if have_cycles:
            line += " %d | %d | %.1f |" % (r["cycles_min"], r["cycles_max"], r["cycles_mean"])
            if mhz:
                line += " %.2f | %.2f |" % (r["us_mean"], r["us_max"])
        print(line)
    if wcet:
        print("\nWCET bound of the control step (max over every step.* case): %d instructions (%s)"
              % (wcet["insns"], wcet["case"]))
        if have_cycles:
            print("WCET bound in cycles (estimate, zero-wait-state, TRM tables): %d cycles (%s)%s"
                  % (wcet["cycles"], wcet["cycles_case"],
                     ", %.2f µs at %.0f MHz" % (wcet["us"], mhz) if mhz else ""))


if __name__ == "__main__":
    main()
