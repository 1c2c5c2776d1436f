#!/usr/bin/python3
"""Turn a `cavoid-cdm tradespace` CSV into the operator's trade-space figure.

Usage: docs/make_conjunction_figures.py TRADESPACE.csv OUT.png [--title TEXT]
           [--blackout-h A,B ...] [--axis-plan PLAN.csv [--axis-label TEXT]]

Four panels (burn time before TCA [h] x dv [m/s], colour log10 Pc after the burn): the
minimum-dv direction and pure radial, in-track and cross-track burns (better sign). Each has
the threshold contour (red) and the exact minimum-dv curve (black dashes). --blackout-h A,B
(hours before TCA, repeatable, as cavoid-cdm plan's) shades each blackout window in every
panel; --axis-plan takes the CSV of `cavoid-cdm plan --thrust-axis AXIS` over the same window
and draws its minimum |dv| against burn time as a second line (white, under the dashes; its
blackout rows, which have no burn, are gaps). Debian's python3-matplotlib and numpy only.
"""
import argparse
import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def blackout_hours(text):
    """'A,B' as (A, B) hours, either order; bad input names the text."""
    parts = text.split(",")
    if len(parts) != 2:
        raise SystemExit(f"--blackout-h '{text}': expected A,B (two hours before TCA)")
    a, b = sorted(float(p) for p in parts)
    if a < 0:
        raise SystemExit(f"--blackout-h '{text}': a negative time")
    return a, b


def read_axis_plan(path):
    """(hours, dv_min_mps) of a plan sweep; NaN (a gap) where the row has no burn."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows or "dv_min_mps" not in rows[0]:
        raise SystemExit(f"{path}: not a cavoid-cdm plan CSV (no dv_min_mps column)")
    hours = np.array([float(r["t_before_tca_s"]) / 3600.0 for r in rows])
    dv = np.array([float(r["dv_min_mps"]) if r["dv_min_mps"] else np.nan for r in rows])
    return hours, dv


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv")
    ap.add_argument("png")
    ap.add_argument("--title", default="")
    ap.add_argument("--blackout-h", action="append", default=[], help="A,B hours before TCA (repeatable)")
    ap.add_argument("--axis-plan", default="", help="cavoid-cdm plan --thrust-axis CSV (a sweep)")
    ap.add_argument("--axis-label", default="fixed-axis minimum dv")
    args = ap.parse_args()
    blackouts = [blackout_hours(b) for b in args.blackout_h]
    axis_line = read_axis_plan(args.axis_plan) if args.axis_plan else None
    with open(args.csv, newline="") as f:
        rows = list(csv.DictReader(f))
    t = np.array(sorted({float(r["t_before_tca_s"]) for r in rows}))
    dv = np.array(sorted({float(r["dv_mps"]) for r in rows}))
    ti = {v: i for i, v in enumerate(t)}
    di = {v: i for i, v in enumerate(dv)}
    columns = ["pc_optimal_direction", "pc_radial", "pc_intrack", "pc_crosstrack"]
    titles = ["minimum-dv direction", "radial", "in-track", "cross-track"]
    grids = {c: np.full((len(dv), len(t)), np.nan) for c in columns}
    dv_min = np.full(len(t), np.nan)
    threshold = float(rows[0]["threshold_pc"])
    for r in rows:
        i, j = ti[float(r["t_before_tca_s"])], di[float(r["dv_mps"])]
        for c in columns:
            grids[c][j, i] = max(float(r[c]), 1e-300)
        if r["dv_min_mps"]:
            dv_min[i] = float(r["dv_min_mps"])
    hours = t / 3600.0
    fig, axes = plt.subplots(2, 2, figsize=(11, 7.5), sharex=True, sharey=True, constrained_layout=True)
    vmin = max(-12.0, np.floor(np.nanmin(np.log10(grids["pc_optimal_direction"]))))
    vmax = np.ceil(np.nanmax(np.log10(grids["pc_optimal_direction"])))
    for ax, c, title in zip(axes.flat, columns, titles):
        z = np.log10(grids[c])
        mesh = ax.pcolormesh(hours, dv, z, shading="auto", cmap="viridis", vmin=vmin, vmax=vmax)
        if threshold > 0 and np.nanmin(z) < np.log10(threshold) < np.nanmax(z):
            ax.contour(hours, dv, z, levels=[np.log10(threshold)], colors="red", linewidths=2.5)
        for k, (a, b) in enumerate(blackouts):
            ax.axvspan(a, b, facecolor="0.85", edgecolor="0.3", hatch="//", alpha=0.55, zorder=3,
                       label="blackout" if k == 0 else None)
        if axis_line is not None:  # under the dashes: where the two coincide both stay visible
            ax.plot(axis_line[0], axis_line[1], color="white", linewidth=3.0, label=args.axis_label, zorder=4)
        ax.plot(hours, dv_min, "k--", linewidth=1.2, label="exact minimum dv", zorder=5)
        ax.set_title(title)
        ax.set_xlim(hours.max(), hours.min())  # time runs towards TCA, left to right
        ax.set_ylim(dv.min(), dv.max())
    for ax in axes[1]:
        ax.set_xlabel("burn time before TCA [h]")
    for ax in axes[:, 0]:
        ax.set_ylabel("dv [m/s]")
    axes[0, 0].legend(loc="upper right", fontsize=8)
    bar = fig.colorbar(mesh, ax=axes, shrink=0.9)
    bar.set_label("log10 Pc after the burn" + (f" (red: Pc = {threshold:g})" if threshold > 0 else ""))
    if args.title:
        fig.suptitle(args.title)
    fig.savefig(args.png, dpi=110)


if __name__ == "__main__":
    main()
