#!/usr/bin/python3
"""Figures for docs/gavigan-reproduction.md from cavoid-sweep's CSV (the memo's Figs. 2-7).

Usage: make_gavigan_figures.py SWEEP.csv OUT_DIR
SWEEP.csv must come from `cavoid-sweep --method both` (columns dv_nlopt_mps etc.).
"""
import csv
import sys
from pathlib import Path

import matplotlib
import matplotlib.ticker

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def load(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    data = {}
    for regime in sorted({r["regime"] for r in rows}):
        sel = [r for r in rows if r["regime"] == regime]
        col = lambda name: np.array([float(r[name]) for r in sel])  # noqa: E731
        data[regime] = {
            "t_h": col("t_before_tca_s") / 3600.0,
            "dv": col("dv_min_mps"),
            "dv_nlopt": col("dv_nlopt_mps"),
            "theory": col("dv_intrack_theory_mps"),
            "ddv_dt": col("ddv_dt_mps_per_h"),
            "radial": np.array([r["exit_axis"] == "radial" for r in sel]),
        }
    return data


def style(ax, title, ylabel):
    ax.set_title(title)
    ax.set_xlabel("burn time before TCA [h]")
    ax.set_ylabel(ylabel)
    ax.grid(True, which="both", alpha=0.3)
    ax.invert_xaxis()  # as in the memo: time runs towards TCA from left to right


def main(csv_path, out_dir):
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    names = {"leo": ("LEO 800 km, box 0.2/1/1 km", 2), "geo": ("GEO 35 786 km, box 10/10/10 km", 5)}
    for regime, d in load(csv_path).items():
        label, fig_no = names[regime]
        fig, ax = plt.subplots(figsize=(7, 4.2))
        ax.semilogy(d["t_h"], d["dv"], label="exact minimum (closed form)", lw=2)
        ax.semilogy(d["t_h"], d["dv_nlopt"], "--", label="NLopt multistart (certified)", lw=1)
        ax.semilogy(d["t_h"][d["radial"]], d["dv"][d["radial"]], ".", ms=2, label="exits through the radial face")
        style(ax, f"Memo Fig. {fig_no} equivalent: minimum delta-v, {label}", "delta-v [m/s]")
        ax.legend()
        fig.tight_layout()
        fig.savefig(out / f"gavigan-{regime}-dv-optimised.png", dpi=110)
        plt.close(fig)

        fig, ax = plt.subplots(figsize=(7, 4.2))
        ax.semilogy(d["t_h"], d["theory"], label="in-track only, memo Eq. (6)", lw=2)
        ax.semilogy(d["t_h"], d["dv"], "--", label="exact minimum, any direction", lw=1)
        ax.set_ylim(min(d["dv"]) / 2, max(d["dv"]) * 20)
        style(ax, f"Memo Fig. {fig_no + 1} equivalent: in-track theory, {label}", "delta-v [m/s]")
        ax.legend()
        fig.tight_layout()
        fig.savefig(out / f"gavigan-{regime}-dv-intrack-theory.png", dpi=110)
        plt.close(fig)

        fig, ax = plt.subplots(figsize=(7, 4.2))
        numeric = np.gradient(d["theory"], d["t_h"])  # the memo's numerical derivative of Eq. (6)
        ax.plot(d["t_h"], numeric, label="numerical d/dt of Eq. (6)", lw=2)
        ax.plot(d["t_h"], d["ddv_dt"], "--", label="analytic d(dv_min)/dt (ddv_dt_mps_per_h)", lw=1)
        ax.set_yscale("symlog", linthresh=1e-5)
        ax.yaxis.set_major_locator(matplotlib.ticker.SymmetricalLogLocator(base=100, linthresh=1e-5))
        style(ax, f"Memo Fig. {fig_no + 2} equivalent: derivative, {label}", "d(delta-v)/d(t before TCA) [m/s per h]")
        ax.legend()
        fig.tight_layout()
        fig.savefig(out / f"gavigan-{regime}-ddv-dt.png", dpi=110)
        plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
