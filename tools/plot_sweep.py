#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Draws the figures of an auv-sweep campaign from its JSON lines (docs/sweep.md).

Reads one or more RUNS.jsonl files (auv-sweep --out; the files of seed ranges may be given
together) and writes into DIR:
  PREFIX_error.png     box plots of avg_m and max_m per condition (and sweep point), one box per
                       controller, log scale
  PREFIX_activity.png  box plots of the thrust activity: total variation of the commands summed
                       over the thrusters (%), and the time at saturation summed over them (s)
  PREFIX_tradeoff.png  only for a sweep (runs with a "point"): per controller, the median avg_m
                       and the median max_m against the median total variation, one point per
                       value of the swept key (e.g. the observer bandwidth from 3 to 30 rad/s),
                       joined in the order of the key and labelled with its value
Boxes: the median, the quartiles, whiskers at 1.5 IQR, outliers as dots, over the runs with status
ok; a label says how many runs failed. Exit status: 0 written, 1 a figure could not be written,
2 bad input (unreadable or malformed runs file, no runs, matplotlib missing).
"""
import argparse
import json
import math
import os
import sys

COLOURS = {"ntsm": "tab:red", "ladrc": "tab:blue", "pid": "tab:green"}
LABELS = {"ntsm": "NTSM-ADRDC", "ladrc": "LADRC", "pid": "PID"}
FIELDS = ("condition", "point", "controller", "seed_index", "status", "avg_m", "max_m", "tv_total_pct",
          "sat_total_s")


class BadInput(Exception):
    pass


def load(paths):
    runs = []
    for p in paths:
        try:
            with open(p) as f:
                for n, line in enumerate(f, 1):
                    if not line.strip():
                        continue
                    try:
                        r = json.loads(line)
                    except ValueError as e:
                        raise BadInput(f"{p}:{n}: not a JSON line ({e})")
                    if not isinstance(r, dict) or any(k not in r for k in FIELDS) or not isinstance(r["point"], dict):
                        raise BadInput(f"{p}:{n}: not an auv-sweep run (needs {', '.join(FIELDS)})")
                    runs.append(r)
        except OSError as e:
            raise BadInput(f"{p}: {e.strerror}")
    if not runs:
        raise BadInput("no runs in " + ", ".join(paths))
    return runs


def point_label(point):
    return ",".join(f"{k.split('.')[-1]}={v:g}" for k, v in point.items())


def groups_of(runs):
    """(group label, controller) -> ok values per field, in order of first appearance."""
    order, ctrls, data, fails = [], [], {}, {}
    for r in runs:
        g = r["condition"] + ("\n" + point_label(r["point"]) if r["point"] else "")
        if g not in order:
            order.append(g)
        if r["controller"] not in ctrls:
            ctrls.append(r["controller"])
        key = (g, r["controller"])
        d = data.setdefault(key, {"avg_m": [], "max_m": [], "tv_total_pct": [], "sat_total_s": []})
        if r["status"] != "ok":
            fails[key] = fails.get(key, 0) + 1
            continue
        for k in d:
            if isinstance(r[k], (int, float)) and math.isfinite(r[k]):
                d[k].append(r[k])
    return order, ctrls, data, fails


def box_figure(plt, runs, fields, title):
    order, ctrls, data, fails = groups_of(runs)
    fig, axes = plt.subplots(len(fields), 1, figsize=(max(7, 1.2 * len(order) * len(ctrls) / 2 + 2), 3.6 * len(fields)),
                             squeeze=False)
    width = 0.8 / len(ctrls)
    for ax, (field, ylabel, log) in zip(axes[:, 0], fields):
        for ci, c in enumerate(ctrls):
            vals = [data.get((g, c), {}).get(field, []) for g in order]
            pos = [gi + (ci - (len(ctrls) - 1) / 2) * width for gi in range(len(order))]
            kept = [(p, v) for p, v in zip(pos, vals) if v]
            if kept:
                bp = ax.boxplot([v for _, v in kept], positions=[p for p, _ in kept], widths=width * 0.85,
                                patch_artist=True, manage_ticks=False, flierprops={"markersize": 2})
                for b in bp["boxes"]:
                    b.set_facecolor(COLOURS.get(c, "tab:gray"))
                    b.set_alpha(0.5)
            ax.plot([], [], color=COLOURS.get(c, "tab:gray"), lw=6, alpha=0.5, label=LABELS.get(c, c))
        ax.set_xticks(range(len(order)))
        ax.set_xticklabels([g + "".join(f"\n{LABELS.get(c, c)}: {fails[(g, c)]} failed" for c in ctrls
                                        if fails.get((g, c))) for g in order], fontsize=8)
        if log and all(v > 0 for d in data.values() for v in d[field]):
            ax.set_yscale("log")
        ax.set_ylabel(ylabel)
        ax.grid(True, axis="y", alpha=0.3)
        ax.legend(fontsize=8)
    axes[0, 0].set_title(title)
    return fig


def median(v):
    s = sorted(v)
    return s[(len(s) - 1) // 2] if s else float("nan")  # nearest rank, as auv-sweep's summary


def tradeoff_figure(plt, runs, title):
    swept = [r for r in runs if r["point"]]
    keys = sorted({k for r in swept for k in r["point"]})
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.8))
    for ax, field, ylabel in ((axes[0], "avg_m", "median avg_m (m)"), (axes[1], "max_m", "median max_m (m)")):
        for cond in dict.fromkeys(r["condition"] for r in swept):
            for c in dict.fromkeys(r["controller"] for r in swept):
                pts = {}
                for r in swept:
                    if r["condition"] == cond and r["controller"] == c and r["status"] == "ok":
                        pts.setdefault(tuple(r["point"][k] for k in keys), []).append(r)
                xs, ys, labels = [], [], []
                for p in sorted(pts):
                    xs.append(median([r["tv_total_pct"] for r in pts[p]]))
                    ys.append(median([r[field] for r in pts[p]]))
                    labels.append(",".join(f"{v:g}" for v in p))
                style = {"color": COLOURS.get(c, "tab:gray"), "marker": "o", "ms": 4}
                ax.plot(xs, ys, label=f"{LABELS.get(c, c)} ({cond})", **style)
                for x, y, lab in zip(xs, ys, labels):
                    ax.annotate(lab, (x, y), fontsize=7, textcoords="offset points", xytext=(3, 3))
        ax.set_xlabel("median thrust total variation (%, summed over the thrusters)")
        ax.set_ylabel(ylabel)
        if all(r[field] > 0 for r in swept if r["status"] == "ok"):
            ax.set_yscale("log")
        # The activity spans decades over a bandwidth sweep: log, unless a run had none.
        if all(r["tv_total_pct"] > 0 for r in swept if r["status"] == "ok"):
            ax.set_xscale("log")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(f"{title}: error against thrust activity as {', '.join(keys)} varies (labels: its value)",
                 fontsize=10)
    return fig


def main(argv):
    ap = argparse.ArgumentParser(
        prog="plot_sweep.py", description=__doc__.split("\n\n")[0],
        epilog="\n\n".join(__doc__.split("\n\n")[1:]),
        formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True, metavar="DIR", help="output folder (must exist)")
    ap.add_argument("--name", required=True, metavar="PREFIX", help="file name prefix and figure title")
    ap.add_argument("runs", nargs="+", help="auv-sweep JSON lines files")
    a = ap.parse_args(argv)
    if not os.path.isdir(a.out):
        print(f"plot_sweep.py: error: --out {a.out}: not a folder", file=sys.stderr)
        return 2
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_sweep.py: error: matplotlib missing (apt-get install python3-matplotlib)", file=sys.stderr)
        return 2
    try:
        runs = load(a.runs)
    except BadInput as e:
        print(f"plot_sweep.py: error: {e}", file=sys.stderr)
        return 2
    pre = os.path.join(a.out, a.name)
    figures = [
        ("_error.png", box_figure(plt, runs, (("avg_m", "avg_m (m)", True), ("max_m", "max_m (m)", True)), a.name)),
        ("_activity.png", box_figure(plt, runs, (("tv_total_pct", "total variation (%)", True),
                                                 ("sat_total_s", "time at saturation (s)", False)), a.name)),
    ]
    if any(r["point"] for r in runs):
        figures.append(("_tradeoff.png", tradeoff_figure(plt, runs, a.name)))
    status = 0
    for suffix, fig in figures:
        try:
            fig.tight_layout()
            fig.savefig(pre + suffix, dpi=110)
            print(pre + suffix)
        except OSError as e:
            print(f"plot_sweep.py: error: cannot write {pre + suffix}: {e.strerror}", file=sys.stderr)
            status = 1
        plt.close(fig)
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
