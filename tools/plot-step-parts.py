#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Draws the control step part by part: issue 10's "today" and "floor" beside the step now.

    tools/plot-step-parts.py --out docs/figures/step_parts.png M4F.json [M3.json ...]
    tools/timing-table.sh --plot docs/figures/step_parts.png   (profiles, then calls this)

Each JSON file is one target's figures as tools/insn-profile.py --parts TARGET --json FILE
writes them (instructions per step of the bench's recorded case, step.sequence). One panel per
file, side by side: a group of bars per part, in the order of the issue's table, with the
issue's "today" (when the issue was filed), its "floor" (a minimal hand-written step of the same
math) and the step now. A figure the issue gave as "~N" is drawn hatched; a part the issue has
no figure for has no bar there. The panel's title gives the three totals.

Exit 0 when the picture is written; 2 on bad input (a missing or malformed file, figures that
are not numbers) or when the picture cannot be written.
"""
import argparse
import json
import math
import os
import sys


def fail(msg):
    print("plot-step-parts: " + msg, file=sys.stderr)
    sys.exit(2)


def figure(v, what):
    """(value, approximate) of one table entry: a number, "~N", or None (no figure)."""
    if v is None:
        return None, False
    if isinstance(v, bool):
        raise ValueError("%s: %r is not a number" % (what, v))
    if isinstance(v, (int, float)):
        if not math.isfinite(v) or v < 0:
            raise ValueError("%s: %r is not a count" % (what, v))
        return float(v), False
    if isinstance(v, str) and v.startswith("~"):
        try:
            return figure(float(v[1:]), what)[0], True
        except ValueError:
            pass
    raise ValueError("%s: %r is neither a number nor \"~N\"" % (what, v))


def load(path):
    try:
        with open(path) as f:
            d = json.load(f)
    except (OSError, ValueError) as e:
        fail("%s: %s" % (path, e))
    try:
        if not isinstance(d, dict) or not isinstance(d.get("parts"), list) or not d["parts"]:
            raise ValueError("expected an object with a non-empty \"parts\" list")
        rows = []
        for i, p in enumerate(d["parts"]):
            if not isinstance(p, dict) or not isinstance(p.get("name"), str):
                raise ValueError("part %d: expected an object with a \"name\"" % i)
            now, _ = figure(p.get("now"), "%s: now" % p["name"])
            if now is None:
                raise ValueError("%s: no \"now\" figure" % p["name"])
            rows.append((p["name"], figure(p.get("today"), p["name"] + ": today"),
                         figure(p.get("floor"), p["name"] + ": floor"), now))
        total, _ = figure(d.get("total"), "total")
        if total is None:
            raise ValueError("no \"total\"")
        issue = d.get("issue_total")
        if issue is not None and (not isinstance(issue, list) or len(issue) != 2):
            raise ValueError("issue_total: expected [today, floor]")
        issue = [figure(v, "issue_total")[0] for v in issue] if issue else None
    except ValueError as e:
        fail("%s: %s" % (path, e))
    return {"target": str(d.get("target", os.path.basename(path))), "rows": rows, "total": total,
            "issue": issue}


TITLES = {"m4f": "Cortex-M4F, float", "m3": "Cortex-M3, Q16.16"}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog=__doc__.split("\n", 2)[2])
    ap.add_argument("json", nargs="+", help="a target's figures (tools/insn-profile.py --json)")
    ap.add_argument("--out", required=True, help="the picture to write (.png or .svg)")
    a = ap.parse_args()
    panels = [load(p) for p in a.json]

    import matplotlib
    matplotlib.use("Agg")
    matplotlib.rcParams["svg.fonttype"] = "none"  # an SVG's text stays text (searchable)
    import matplotlib.pyplot as plt
    from matplotlib.patches import Patch

    n_rows = max(len(p["rows"]) for p in panels)
    fig, axes = plt.subplots(1, len(panels), figsize=(3.0 + 4.5 * len(panels), 0.5 * n_rows + 1.8),
                             squeeze=False)
    colours = {"today": "#bbbbbb", "floor": "#4c9a6a", "now": "#2d5fa8"}
    h = 0.26
    first_names = [r[0] for r in panels[0]["rows"]]
    for i, (ax, p) in enumerate(zip(axes[0], panels)):
        names = [r[0] for r in p["rows"]]
        ys = range(len(names))
        for j, (key, off) in enumerate((("today", -h), ("floor", 0.0), ("now", h))):
            for y, r in zip(ys, p["rows"]):
                if key == "now":
                    v, approx = r[3], False
                else:
                    v, approx = r[1] if key == "today" else r[2]
                if v is None:
                    continue
                ax.barh(y + off, v, height=h, color=colours[key], hatch="//" if approx else None,
                        edgecolor="white" if approx else colours[key], linewidth=0)
                if key == "now":
                    ax.text(v, y + off, " %.0f" % v, va="center", fontsize=7)
        ax.set_yticks(list(ys))
        # The parts' names once, on the left, where every panel has the same parts.
        ax.set_yticklabels(names if i == 0 or names != first_names else [], fontsize=8)
        ax.invert_yaxis()
        ax.set_xlabel("instructions per step (recorded case, mean)")
        ax.grid(axis="x", alpha=0.3)
        title = TITLES.get(p["target"], p["target"])
        if p["issue"]:
            title += "\ntotal: %.0f when filed, %.0f floor, %.0f now" % (p["issue"][0], p["issue"][1], p["total"])
        else:
            title += "\ntotal now: %.0f" % p["total"]
        ax.set_title(title, fontsize=10)
    handles = [Patch(color=colours["today"], label="issue 10: when filed"),
               Patch(color=colours["floor"], label="issue 10: floor"),
               Patch(color=colours["now"], label="now"),
               Patch(facecolor="#999999", hatch="//", edgecolor="white", label="the issue's \"~\" figure")]
    fig.legend(handles=handles, loc="lower center", ncol=4, fontsize=8, frameon=False)
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    try:
        fig.savefig(a.out, dpi=110)
    except (OSError, ValueError) as e:
        fail("cannot write %s: %s" % (a.out, e))
    print("plot-step-parts: wrote %s (%d panel%s)" % (a.out, len(panels), "" if len(panels) == 1 else "s"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
