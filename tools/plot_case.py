#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Draws the paper's kinds of figures from auv-sim CSV files of one scenario.

Each CSV is one controller's run (file name <scenario>_<controller>_<scalar>.csv, as auv-sim
writes it). Writes into DIR, all controllers on the same axes, the reference dashed black (as
the paper's Figures 5-14), NTSM-ADRDC drawn over LADRC:
  PREFIX_3d.png      3D trajectory against reference
  PREFIX_xyz.png     x, y, z against reference
  PREFIX_att.png     pitch theta and heading psi against reference
  PREFIX_errors.png  position errors, the whole run and zoomed from the metrics window start
  PREFIX_E.png       E(t): linear, log with the convergence threshold, zoomed from the window start
  PREFIX_tau.png     the five control inputs
  PREFIX_thr.png     each thruster's command in % of its limit, with the limits (needs the
                     thr<i>_pct columns)
  PREFIX_z3.png      per channel x, y, z, theta, psi the observer's z3 against the disturbance
                     w the plant applied in that channel's coordinates and the true total
                     disturbance f + w that z3 estimates (needs the z3_/w_/f_ columns with
                     values; docs/usage.md "Observer columns"); zoomed from --observer-from
The window start and the threshold label the figures; auv-sim passes the scenario's own.
Exit status: 0 written, 1 a figure could not be written, 2 bad input (missing or malformed CSV,
matplotlib missing).
"""
import argparse
import csv
import math
import os
import sys

# The default thruster layout (core/include/auv/core/vehicle.hpp, defaultThrusterLayout):
# index -> what it is. Thr6 and Thr7 of the bus are unused by this vehicle.
THRUSTER_NAMES = ["0: surge, stern port", "1: surge, stern starboard", "2: sway, bow",
                  "3: sway, stern", "4: heave, bow", "5: heave, stern"]
COLOURS = {"NTSM-ADRDC": "tab:red", "LADRC": "tab:blue", "PID": "tab:green"}
# Drawing order: the baseline first, NTSM-ADRDC last (on top); its millimetre errors would
# otherwise disappear under LADRC's decimetre ones.
ZORDER = {"LADRC": 2, "PID": 2, "NTSM-ADRDC": 3}


def load(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise ValueError(f"{path}: no rows")
    return {k: [float(r[k]) for r in rows] for k in rows[0].keys()}


def label_of(path):
    base = os.path.basename(path)[:-4]
    parts = base.split("_")
    ctrl = parts[-2] if len(parts) >= 3 else base
    return {"ntsm": "NTSM-ADRDC", "ladrc": "LADRC", "pid": "PID"}.get(ctrl, ctrl)


def style(lab, lw=1.0):
    return {"color": COLOURS.get(lab), "lw": lw, "label": lab, "zorder": ZORDER.get(lab, 2)}


def positive_float(text):
    v = float(text)
    if not math.isfinite(v) or v < 0:
        raise argparse.ArgumentTypeError(f"'{text}' is not a finite number >= 0")
    return v


def window(d, t0):
    """Indices of the rows at or after t0 (the metrics window)."""
    return [i for i, t in enumerate(d["t_s"]) if t >= t0]


def zoom_limits(ax, series):
    lo = min(min(s) for s in series if s)
    hi = max(max(s) for s in series if s)
    pad = 0.08 * (hi - lo) if hi > lo else max(abs(hi), 1e-6) * 0.1
    ax.set_ylim(lo - pad, hi + pad)


def main(argv):
    ap = argparse.ArgumentParser(
        prog="plot_case.py", description=__doc__.split("\n\n")[0],
        epilog="\n\n".join(__doc__.split("\n\n")[1:]),
        formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True, metavar="DIR", help="output folder (must exist)")
    ap.add_argument("--name", required=True, metavar="PREFIX",
                    help="file name prefix and figure title, e.g. paper-disturbed_double")
    ap.add_argument("--window-start", type=positive_float, default=20.0, metavar="S",
                    help="start of the metrics window in s (default 20, the scenario default)")
    ap.add_argument("--threshold", type=positive_float, default=0.05, metavar="M",
                    help="convergence threshold of E in m (default 0.05, the scenario default)")
    ap.add_argument("--observer-from", type=positive_float, default=10.0, metavar="S",
                    help="the z3 figure's vertical range covers t >= S, after the start's "
                         "transient (default 10, auv-sim's kObserverFiguresFromS)")
    ap.add_argument("csv", nargs="+", help="one auv-sim CSV per controller")
    a = ap.parse_args(argv)
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_case.py: error: matplotlib missing (apt-get install python3-matplotlib)",
              file=sys.stderr)
        return 2
    runs = []
    for p in a.csv:
        try:
            runs.append((label_of(p), load(p)))
        except (OSError, ValueError, KeyError) as e:
            print(f"plot_case.py: error: {e}", file=sys.stderr)
            return 2
    runs.sort(key=lambda r: ZORDER.get(r[0], 2))
    ref = runs[0][1]
    pre = os.path.join(a.out, a.name)
    t0, thr = a.window_start, a.threshold
    t0_label = f"window start {t0:g} s"

    def save(fig, suffix):
        fig.tight_layout()
        fig.savefig(pre + suffix, dpi=110)
        plt.close(fig)

    fig = plt.figure(figsize=(7, 6))
    ax = fig.add_subplot(projection="3d")
    ax.plot(ref["xd_m"], ref["yd_m"], ref["zd_m"], "k--", lw=1.2, label="reference")
    for lab, d in runs:
        ax.plot(d["x_m"], d["y_m"], d["z_m"], **style(lab))
    ax.set_xlabel("x (m)"); ax.set_ylabel("y (m)"); ax.set_zlabel("z (m)")
    ax.invert_zaxis()
    ax.set_title(f"{a.name}: 3D trajectory")
    ax.legend()
    save(fig, "_3d.png")

    def against_reference(keys, ylabels, scale, title, suffix):
        fig, axs = plt.subplots(len(keys), 1, figsize=(8, 2.4 * len(keys) + 0.5), sharex=True)
        for ax, (k, kd), yl in zip(axs, keys, ylabels):
            ax.plot(ref["t_s"], [scale * v for v in ref[kd]], "k--", lw=1.2, label="reference",
                    zorder=4)
            for lab, d in runs:
                ax.plot(d["t_s"], [scale * v for v in d[k]], **style(lab))
            ax.set_ylabel(yl); ax.grid(alpha=0.3)
        axs[0].legend(loc="best"); axs[-1].set_xlabel("t (s)")
        axs[0].set_title(f"{a.name}: {title}")
        save(fig, suffix)

    against_reference([("x_m", "xd_m"), ("y_m", "yd_m"), ("z_m", "zd_m")],
                      ["x (m)", "y (m)", "z (m)"], 1.0, "position against reference", "_xyz.png")
    against_reference([("theta_rad", "thetad_rad"), ("psi_rad", "psid_rad")],
                      ["theta (deg)", "psi (deg)"], 180.0 / math.pi,
                      "pitch and heading against reference", "_att.png")

    fig, axs = plt.subplots(3, 2, figsize=(12, 7), sharex="col")
    for row, (k, kd) in enumerate((("x_m", "xd_m"), ("y_m", "yd_m"), ("z_m", "zd_m"))):
        zoomed = []
        for lab, d in runs:
            e = [p - r for p, r in zip(d[k], d[kd])]
            w = window(d, t0)
            axs[row][0].plot(d["t_s"], e, **style(lab))
            axs[row][1].plot([d["t_s"][i] for i in w], [1e3 * e[i] for i in w], **style(lab))
            zoomed.append([1e3 * e[i] for i in w])
        axs[row][0].set_ylabel(f"e{k[0]} (m)")
        axs[row][1].set_ylabel(f"e{k[0]} (mm)")
        if any(zoomed):
            zoom_limits(axs[row][1], zoomed)
        for ax in axs[row]:
            ax.grid(alpha=0.3)
        axs[row][0].axvline(t0, color="grey", ls=":", lw=1)
    axs[0][0].legend(loc="best")
    axs[0][0].set_title(f"{a.name}: position errors")
    axs[0][1].set_title(f"from the {t0_label}")
    axs[-1][0].set_xlabel("t (s)"); axs[-1][1].set_xlabel("t (s)")
    save(fig, "_errors.png")

    fig, axs = plt.subplots(1, 3, figsize=(15, 4))
    zoomed = []
    for lab, d in runs:
        axs[0].plot(d["t_s"], d["E_m"], **style(lab))
        axs[1].semilogy(d["t_s"], [max(e, 1e-6) for e in d["E_m"]], **style(lab))
        w = window(d, t0)
        axs[2].plot([d["t_s"][i] for i in w], [1e3 * d["E_m"][i] for i in w], **style(lab))
        zoomed.append([1e3 * d["E_m"][i] for i in w])
    for ax in axs[:2]:
        ax.axhline(thr, color="grey", ls=":", lw=1, label=f"threshold {thr:g} m")
        ax.axvline(t0, color="grey", ls="--", lw=0.8, label=t0_label)
        ax.set_ylabel("E (m)")
    axs[2].set_ylabel("E (mm)")
    if any(zoomed):
        zoom_limits(axs[2], zoomed)
    for ax in axs:
        ax.set_xlabel("t (s)"); ax.grid(alpha=0.3)
    axs[0].legend(); axs[0].set_title(f"{a.name}: E(t)")
    axs[1].set_title("E(t), log scale"); axs[2].set_title(f"E(t) from the {t0_label}")
    save(fig, "_E.png")

    names = [("tau_u_N", "tau_u (N)"), ("tau_v_N", "tau_v (N)"), ("tau_w_N", "tau_w (N)"),
             ("tau_q_Nm", "tau_q (N m)"), ("tau_r_Nm", "tau_r (N m)")]
    fig, axs = plt.subplots(5, 1, figsize=(8, 10), sharex=True)
    for ax, (k, yl) in zip(axs, names):
        for lab, d in runs:
            ax.plot(d["t_s"], d[k], **style(lab, 0.9))
        ax.set_ylabel(yl); ax.grid(alpha=0.3)
        # The first seconds ask for kilonewtons, the rest for tens of newtons: a log scale
        # shows both, where a channel spans that much.
        vals = sorted(abs(v) for _, d in runs for v in d[k])
        if vals[-1] > 100 * max(vals[len(vals) // 2], 1e-9):
            ax.set_yscale("symlog", linthresh=max(vals[len(vals) // 2], 1e-3))
    axs[0].legend(loc="best"); axs[-1].set_xlabel("t (s)")
    axs[0].set_title(f"{a.name}: control inputs")
    save(fig, "_tau.png")

    cols = [c for c in ref if c.startswith("thr") and c.endswith("_pct")]
    if cols:
        fig, axs = plt.subplots(len(cols), 1, figsize=(8, 1.7 * len(cols) + 0.6), sharex=True)
        for i, (ax, c) in enumerate(zip(axs, cols)):
            for lab, d in runs:
                ax.plot(d["t_s"], d[c], **style(lab, 0.9))
            for lim in (-100, 100):
                ax.axhline(lim, color="k", ls="--", lw=0.8, label="limit +-100 %" if lim > 0 else None)
            # Commands of a few % next to limits of 100 %: symmetric log, linear within +-1 %.
            ax.set_yscale("symlog", linthresh=1.0)
            ax.set_ylim(-130, 130)
            ticks = [-100, -10, -1, 0, 1, 10, 100]
            ax.set_yticks(ticks)
            ax.set_yticklabels([f"{t:g}" for t in ticks])
            ax.minorticks_off()
            ax.set_ylabel("%")
            ax.set_title(f"thruster {THRUSTER_NAMES[i] if i < len(THRUSTER_NAMES) else c}",
                         fontsize=9, loc="left")
            ax.grid(alpha=0.3)
        axs[0].legend(loc="upper right", fontsize=8)
        axs[-1].set_xlabel("t (s)")
        fig.suptitle(f"{a.name}: thruster commands (% of limit)")
        save(fig, "_thr.png")

    observer_figure(plt, runs, a.name, a.observer_from, save)
    return 0


# Channel, coordinate unit of the CSV columns, axis unit.
OBSERVER_CHANNELS = [("x", "m", "m/s$^2$"), ("y", "m", "m/s$^2$"), ("z", "m", "m/s$^2$"),
                     ("theta", "rad", "rad/s$^2$"), ("psi", "rad", "rad/s$^2$")]


def observer_figure(plt, runs, name, t_from, save):
    """PREFIX_z3.png, if the runs carry the observer's z3 (auv-sim's in-process CSV)."""
    def has(d, k):
        return k in d and any(math.isfinite(v) for v in d[k])
    runs = [(lab, d) for lab, d in runs
            if all(has(d, f"z3_{c}_{u}_s2") for c, u, _ in OBSERVER_CHANNELS)]
    if not runs:
        return
    # Each run's truth is its own (f depends on the path flown); w of the run drawn last
    # (NTSM-ADRDC's, if present): w depends on the attitude only, which the runs share closely.
    ref = runs[-1][1]
    fig, axs = plt.subplots(len(OBSERVER_CHANNELS), 1, figsize=(9, 12), sharex=True)
    for ax, (c, u, unit) in zip(axs, OBSERVER_CHANNELS):
        w_key, f_key, z3_key = f"w_{c}_{u}_s2", f"f_{c}_{u}_s2", f"z3_{c}_{u}_s2"
        shown = []
        for lab, d in runs:
            idx = window(d, t_from)
            ax.plot(d["t_s"], d[f_key], color=COLOURS.get(lab), lw=3.0, alpha=0.3, zorder=1,
                    label=f"f + w, {lab} (true total disturbance)")
            ax.plot(d["t_s"], d[z3_key], color=COLOURS.get(lab), lw=0.8,
                    zorder=ZORDER.get(lab, 2), label=f"z3, {lab}")
            shown += [[d[z3_key][i] for i in idx], [d[f_key][i] for i in idx]]
        ax.plot(ref["t_s"], ref[w_key], "k--", lw=1.2, zorder=4,
                label="w = B(theta, psi) d (plant's disturbance)")
        shown.append([ref[w_key][i] for i in window(ref, t_from)])
        if any(shown):
            zoom_limits(ax, shown)
        ax.axvline(t_from, color="grey", ls=":", lw=1)
        ax.set_ylabel(f"{c} ({unit})")
        ax.grid(alpha=0.3)
    axs[0].legend(loc="best", fontsize=8)
    axs[-1].set_xlabel("t (s)")
    axs[0].set_title(f"{name}: observer z3 against the plant's disturbance (range from t = {t_from:g} s)")
    save(fig, "_z3.png")


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except OSError as e:
        print(f"plot_case.py: error: {e}", file=sys.stderr)
        sys.exit(1)
