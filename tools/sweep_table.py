#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Markdown tables of an auv-sweep summary (auv-sweep --summary FILE, or summarize --json FILE).

  tools/sweep_table.py SUMMARY.json [--mm]

One row per condition (and sweep point) and controller: runs, failures, median and p95 of the
average error, median and worst of the maximum error, median convergence time (or how many
never converged), median thrust activity (total variation of the commands, summed over the
thrusters, %) and median time at saturation (s, summed over the thrusters). The figures are the
summary's, printed to three significant digits; --mm gives the errors in millimetres.
Exit status: 0 printed, 2 bad input (unreadable file, not a summary)."""

import argparse
import json
import sys


def fmt(v, scale=1.0):
    if v is None:
        return "never"
    v = v * scale
    if v == 0:
        return "0"
    return f"{v:.3g}"


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("summary")
    p.add_argument("--mm", action="store_true", help="errors in millimetres instead of metres")
    a = p.parse_args()
    try:
        with open(a.summary, encoding="utf-8") as f:
            groups = json.load(f)["groups"]
    except (OSError, ValueError, KeyError, TypeError) as e:
        print(f"sweep_table.py: error: {a.summary}: not an auv-sweep summary ({e})", file=sys.stderr)
        return 2
    unit, scale = ("mm", 1000.0) if a.mm else ("m", 1.0)
    print(f"| condition | controller | runs | failed | avg E median / p95 ({unit}) | max E median / worst ({unit}) "
          "| converged (median s) | thrust TV median (%) | saturated median (s) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for g in groups:
        point = ", ".join(f"{k} = {v:g}" for k, v in (g.get("point") or {}).items())
        cond = g["condition"] + (f" ({point})" if point else "")
        c = g["converge_s"]
        conv = fmt(c["median"]) if c["median"] is not None else f"never ({c['never']} of {g['count']})"
        print(f"| {cond} | {g['controller']} | {g['count']} | {g['failures']} "
              f"| {fmt(g['avg_m']['median'], scale)} / {fmt(g['avg_m']['p95'], scale)} "
              f"| {fmt(g['max_m']['median'], scale)} / {fmt(g['max_m']['worst'], scale)} "
              f"| {conv} | {fmt(g['tv_total_pct']['median'])} | {fmt(g['sat_total_s']['median'])} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
