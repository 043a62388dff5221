#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Folds a per-address instruction profile into functions, or into the control step's parts.

    tools/run-qemu.sh --board an386 IMAGE.elf --insn-profile P.txt --profile-intervals 1:2001
    tools/insn-profile.py IMAGE.elf P.txt [--per N] [--top K]
    tools/insn-profile.py IMAGE.elf P.txt --per 2001 --parts m4f|m3|none [--json FILE] [--max-unattributed N] [--verbose]

P.txt holds "0xADDR COUNT" lines (tools/qemu-insn-plugin, profile=FILE): instructions executed
at each address inside the profiled intervals. Each address is attributed to the function symbol
that contains it (arm-none-eabi-nm -S, demangled); --per N divides by the number of intervals
(so the figures are per step), --top K prints the K largest (default 40). Addresses no symbol
covers are listed as "?".

--parts folds the bench's recorded case (step.sequence, intervals 1..2001 of firmware/bench: the
frame that completes a sample through the three ThrCmd frames pushed) into the parts of issue
10's table instead (tools/lib/step_parts.py says how), as a markdown table beside the issue's
"today" and "floor" columns for that target (none: without them); --json FILE also writes the
table's figures as JSON, for tools/plot-step-parts.py. --max-unattributed N exits 1 if more
than N instructions per step belong to no part (a renamed function that no pattern names any
more); --verbose lists on stderr the functions behind each part. Exit 2 on bad input.
"""
import argparse
import bisect
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "lib"))
import step_parts  # noqa: E402


def symbols(elf):
    out = subprocess.run(["arm-none-eabi-nm", "-C", "-S", "--defined-only", elf],
                         check=True, capture_output=True, text=True).stdout
    syms = []
    for line in out.splitlines():
        parts = line.split(maxsplit=3)
        if len(parts) != 4 or parts[2] not in "tTwW":
            continue
        start, size = int(parts[0], 16) & ~1, int(parts[1], 16)
        if size:
            syms.append((start, start + size, parts[3]))
    syms.sort()
    return syms


def parts(a, syms, counts):
    try:
        per_part, why, helpers = step_parts.attribute(a.elf, syms, counts)
    except (OSError, subprocess.CalledProcessError) as e:
        print("insn-profile: cannot read %s: %s" % (a.elf, e), file=sys.stderr)
        return 2
    if a.verbose:
        for (k, fn), c in sorted(why.items(), key=lambda kv: (kv[0][0], -kv[1])):
            print("%-40.40s %8.1f  %s" % (step_parts.PARTS[k][0], c / a.per, fn), file=sys.stderr)
        for name, (c, fr) in sorted(helpers.items(), key=lambda kv: -kv[1][0]):
            spread = ", ".join("%s %.2f" % ("unattributed" if k is None else step_parts.PARTS[k][0][:24], f)
                               for k, f in fr.items())
            print("helper %8.1f  %s: %s" % (c / a.per, name, spread), file=sys.stderr)
    lines, unattributed = step_parts.table(per_part, a.per, a.parts)
    print("\n".join(lines))
    if a.json:
        try:
            with open(a.json, "w") as f:
                json.dump(step_parts.summary(per_part, a.per, a.parts), f, indent=1)
                f.write("\n")
        except OSError as e:
            print("insn-profile: cannot write %s: %s" % (a.json, e), file=sys.stderr)
            return 2
    if a.max_unattributed is not None and unattributed > a.max_unattributed:
        print("insn-profile: %.0f instructions per step belong to no part, above %g"
              % (unattributed, a.max_unattributed), file=sys.stderr)
        return 1
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog=__doc__.split("\n", 2)[2])
    ap.add_argument("elf")
    ap.add_argument("profile")
    ap.add_argument("--per", type=int, default=1, help="divide the counts by N (intervals)")
    ap.add_argument("--top", type=int, default=40)
    ap.add_argument("--parts", choices=sorted(step_parts.ISSUE) + ["none"],
                    help="fold into the control step's parts, with issue 10's columns for this target")
    ap.add_argument("--json", metavar="FILE",
                    help="with --parts: also write the table's figures to FILE (tools/plot-step-parts.py)")
    ap.add_argument("--max-unattributed", type=float, default=None, metavar="N")
    ap.add_argument("--verbose", action="store_true")
    a = ap.parse_args()
    if a.json and not a.parts:
        print("insn-profile: --json needs --parts", file=sys.stderr)
        return 2
    if a.per < 1 or a.top < 1:
        print("insn-profile: --per and --top must be positive", file=sys.stderr)
        return 2
    try:
        syms = symbols(a.elf)
    except (OSError, subprocess.CalledProcessError) as e:
        print("insn-profile: cannot read symbols of %s: %s" % (a.elf, e), file=sys.stderr)
        return 2
    starts = [s[0] for s in syms]
    counts = {}
    try:
        with open(a.profile) as f:
            for n, line in enumerate(f, 1):
                fields = line.split()
                if len(fields) != 2:
                    raise ValueError("line %d: expected '0xADDR COUNT'" % n)
                pc = int(fields[0], 16) & ~1
                counts[pc] = counts.get(pc, 0) + int(fields[1])
    except (OSError, ValueError) as e:
        print("insn-profile: %s: %s" % (a.profile, e), file=sys.stderr)
        return 2
    if a.parts:
        return parts(a, syms, counts)
    totals = {}
    for pc, count in counts.items():
        i = bisect.bisect_right(starts, pc) - 1
        name = syms[i][2] if i >= 0 and pc < syms[i][1] else "?"
        totals[name] = totals.get(name, 0) + count
    grand = sum(totals.values())
    print("%10s %6s  %s" % ("insns", "%", "function"))
    for name, c in sorted(totals.items(), key=lambda kv: -kv[1])[:a.top]:
        print("%10.1f %6.1f  %s" % (c / a.per, 100.0 * c / grand if grand else 0.0, name))
    print("%10.1f %6.1f  total" % (grand / a.per, 100.0))
    return 0


if __name__ == "__main__":
    sys.exit(main())
