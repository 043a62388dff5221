#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Draws the paper's kinds of figures from auv-sim CSV files of one scenario.

usage: plot_case.py --out DIR --name PREFIX CSV [CSV...]

Each CSV is one controller's run (file name <scenario>_<controller>_<scalar>.csv). Writes
PREFIX_3d.png, PREFIX_xyz.png, PREFIX_errors.png, PREFIX_E.png and PREFIX_tau.png into DIR,
all controllers on the same axes, the reference dashed black (as the paper's Figures 5-14).
"""
import argparse
import csv
import os
import sys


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
    return {"ntsm": "NTSM-ADRDC", "ladrc": "LADRC"}.get(ctrl, ctrl)


COLOURS = {"NTSM-ADRDC": "tab:red", "LADRC": "tab:blue"}


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("--name", required=True)
    ap.add_argument("csv", nargs="+")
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
    ref = runs[0][1]
    pre = os.path.join(a.out, a.name)

    fig = plt.figure(figsize=(7, 6))
    ax = fig.add_subplot(projection="3d")
    ax.plot(ref["xd_m"], ref["yd_m"], ref["zd_m"], "k--", lw=1.2, label="reference")
    for lab, d in runs:
        ax.plot(d["x_m"], d["y_m"], d["z_m"], color=COLOURS.get(lab), lw=1.0, label=lab)
    ax.set_xlabel("x (m)"); ax.set_ylabel("y (m)"); ax.set_zlabel("z (m)")
    ax.invert_zaxis()
    ax.set_title(f"{a.name}: 3D trajectory")
    ax.legend()
    fig.tight_layout(); fig.savefig(pre + "_3d.png", dpi=110); plt.close(fig)

    fig, axs = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
    for ax, k, kd in zip(axs, ("x_m", "y_m", "z_m"), ("xd_m", "yd_m", "zd_m")):
        ax.plot(ref["t_s"], ref[kd], "k--", lw=1.2, label="reference")
        for lab, d in runs:
            ax.plot(d["t_s"], d[k], color=COLOURS.get(lab), lw=1.0, label=lab)
        ax.set_ylabel(k.replace("_m", " (m)")); ax.grid(alpha=0.3)
    axs[0].legend(loc="best"); axs[-1].set_xlabel("t (s)")
    axs[0].set_title(f"{a.name}: position against reference")
    fig.tight_layout(); fig.savefig(pre + "_xyz.png", dpi=110); plt.close(fig)

    fig, axs = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
    for ax, k, kd in zip(axs, ("x_m", "y_m", "z_m"), ("xd_m", "yd_m", "zd_m")):
        for lab, d in runs:
            ax.plot(d["t_s"], [p - r for p, r in zip(d[k], d[kd])], color=COLOURS.get(lab),
                    lw=1.0, label=lab)
        ax.set_ylabel("e" + k[0] + " (m)"); ax.grid(alpha=0.3)
    axs[0].legend(loc="best"); axs[-1].set_xlabel("t (s)")
    axs[0].set_title(f"{a.name}: position errors")
    fig.tight_layout(); fig.savefig(pre + "_errors.png", dpi=110); plt.close(fig)

    fig, axs = plt.subplots(1, 2, figsize=(11, 4))
    for lab, d in runs:
        axs[0].plot(d["t_s"], d["E_m"], color=COLOURS.get(lab), lw=1.0, label=lab)
        axs[1].semilogy(d["t_s"], [max(e, 1e-6) for e in d["E_m"]], color=COLOURS.get(lab),
                        lw=1.0, label=lab)
    for ax in axs:
        ax.axhline(0.05, color="grey", ls=":", lw=1, label="0.05 m")
        ax.set_xlabel("t (s)"); ax.set_ylabel("E (m)"); ax.grid(alpha=0.3)
    axs[0].legend(); axs[0].set_title(f"{a.name}: E(t)"); axs[1].set_title("E(t), log scale")
    fig.tight_layout(); fig.savefig(pre + "_E.png", dpi=110); plt.close(fig)

    names = [("tau_u_N", "tau_u (N)"), ("tau_v_N", "tau_v (N)"), ("tau_w_N", "tau_w (N)"),
             ("tau_q_Nm", "tau_q (N m)"), ("tau_r_Nm", "tau_r (N m)")]
    fig, axs = plt.subplots(5, 1, figsize=(8, 10), sharex=True)
    for ax, (k, yl) in zip(axs, names):
        for lab, d in runs:
            ax.plot(d["t_s"], d[k], color=COLOURS.get(lab), lw=0.9, label=lab)
        ax.set_ylabel(yl); ax.grid(alpha=0.3)
        # The first seconds ask for kilonewtons, the rest for tens of newtons: a log scale
        # shows both, where a channel spans that much.
        vals = sorted(abs(v) for _, d in runs for v in d[k])
        if vals[-1] > 100 * max(vals[len(vals) // 2], 1e-9):
            ax.set_yscale("symlog", linthresh=max(vals[len(vals) // 2], 1e-3))
    axs[0].legend(loc="best"); axs[-1].set_xlabel("t (s)")
    axs[0].set_title(f"{a.name}: control inputs")
    fig.tight_layout(); fig.savefig(pre + "_tau.png", dpi=110); plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
