#!/usr/bin/python3
"""Figures and numbers for docs/restitution.md from two cavoid-sweep (or cavoid-cdm plan) CSVs.

Usage: make_restitution_figures.py ALONE.csv JOINT.csv OUT_DIR
       make_restitution_figures.py --cdm ALONE.csv JOINT.csv OUT_DIR
ALONE.csv: `cavoid-sweep --restitution-after-h A --restitution-within-h W` (the minimum-delta-v
avoidance burn and its optimal return); JOINT.csv: the same with --optimise-total (the
avoidance burn that minimises avoidance + return). Writes OUT_DIR/restitution-<regime>.png
and prints a Markdown table for 72 h, 24 h and 1 h before TCA. With --cdm the two CSVs are
`cavoid-cdm plan FILE --restitution-after-h A --restitution-within-h W` without and with
--optimise-total (the Pc criterion of one real conjunction), and the figure is
OUT_DIR/restitution-cdm.png.
"""
import csv
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

NAMES = {"leo": "LEO 800 km, box 0.2/1/1 km", "geo": "GEO 35 786 km, box 10/10/10 km"}
TABLE_HOURS = (72.0, 24.0, 1.0)


def load(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    data = {}
    for regime in sorted({r["regime"] for r in rows}):
        sel = [r for r in rows if r["regime"] == regime]
        col = lambda name: np.array([float(r[name]) for r in sel])  # noqa: E731
        data[regime] = {
            "t_h": col("t_before_tca_s") / 3600.0,
            "avoid": col("dv_min_mps"),
            "ret": col("dv_return_total_mps"),
            "total": col("dv_total_mps"),
            "axis": [r["exit_axis"] for r in sel],
            "t_r1_h": col("t_return_1_after_tca_s") / 3600.0,
            "t_r2_h": col("t_return_2_after_tca_s") / 3600.0,
        }
    return data


def at(d, hours, key):
    k = int(np.argmin(np.abs(d["t_h"] - hours)))
    if abs(d["t_h"][k] - hours) > 1e-9:
        raise SystemExit(f"no row at {hours} h before TCA: sweep with steps that hit it")
    return d[key][k] if key != "axis" else d["axis"][k]


def main(alone_path, joint_path, out_dir):
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    alone, joint = load(alone_path), load(joint_path)
    print("| case | lead [h] | avoidance-only dv [mm/s] | its return [mm/s] | total [mm/s] | return / avoidance "
          "| joint: avoidance [mm/s] | joint: return [mm/s] | joint total [mm/s] | joint face | joint saves |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for regime, a in alone.items():
        j = joint[regime]
        if not np.array_equal(a["t_h"], j["t_h"]):
            raise SystemExit(f"{regime}: the two sweeps have different burn times")
        fig, ax = plt.subplots(figsize=(7, 4.2))
        ax.semilogy(a["t_h"], a["avoid"], label="avoidance only (minimum-delta-v box exit)", lw=1.5)
        ax.semilogy(a["t_h"], a["total"], label="minimum-delta-v exit + its optimal return", lw=2)
        ax.semilogy(j["t_h"], j["total"], "--", label="joint optimum: avoidance + return", lw=1.5)
        ax.semilogy(j["t_h"], j["avoid"], ":", label="joint optimum: its avoidance burn", lw=1.2)
        ax.set_title(f"Avoidance and return delta-v, {NAMES.get(regime, regime)}")
        ax.set_xlabel("avoidance burn time before TCA [h]")
        ax.set_ylabel("delta-v [m/s]")
        ax.grid(True, which="both", alpha=0.3)
        ax.invert_xaxis()
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(out / f"restitution-{regime}.png", dpi=110)
        plt.close(fig)

        fig, ax = plt.subplots(figsize=(7, 3.2))
        ax.plot(a["t_h"], 100 * (1 - j["total"] / a["total"]), lw=1.5)
        ax.set_title(f"Joint optimum's saving on the total, {NAMES.get(regime, regime)}")
        ax.set_xlabel("avoidance burn time before TCA [h]")
        ax.set_ylabel("saving [% of total]")
        ax.grid(True, alpha=0.3)
        ax.invert_xaxis()
        fig.tight_layout()
        fig.savefig(out / f"restitution-{regime}-saving.png", dpi=110)
        plt.close(fig)

        for hours in TABLE_HOURS:
            av, rt, tt = (at(a, hours, key) * 1e3 for key in ("avoid", "ret", "total"))
            jav, jrt, jtt = (at(j, hours, key) * 1e3 for key in ("avoid", "ret", "total"))
            print(f"| {regime} | {hours:g} | {av:.4g} | {rt:.4g} | {tt:.4g} | {rt / av:.3g} | {jav:.4g} | {jrt:.4g} "
                  f"| {jtt:.4g} | {at(j, hours, 'axis')} | {100 * (1 - jtt / tt):.1f}% |")


def load_cdm(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    bad = [r["t_before_tca_s"] for r in rows if r["status"] != "ok" or r["return_status"] != "ok"]
    if bad:
        raise SystemExit(f"{path}: rows not ok at t_before_tca_s = {', '.join(bad)}")
    col = lambda name: np.array([float(r[name]) for r in rows])  # noqa: E731
    return {
        "t_h": col("t_before_tca_s") / 3600.0,
        "avoid": col("dv_min_mps"),
        "ret": col("dv_return_total_mps"),
        "total": col("dv_total_mps"),
        "pc": col("pc_after"),
    }


def main_cdm(alone_path, joint_path, out_dir):
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    a, j = load_cdm(alone_path), load_cdm(joint_path)
    if not np.array_equal(a["t_h"], j["t_h"]):
        raise SystemExit("the two plans have different burn times")
    fig, ax = plt.subplots(figsize=(7, 4.2))
    ax.semilogy(a["t_h"], a["avoid"] * 1e3, label="avoidance only (minimum-|dv| burn to Pc = 1e-4)", lw=1.5)
    ax.semilogy(a["t_h"], a["total"] * 1e3, label="minimum-|dv| burn + its optimal return", lw=2)
    ax.semilogy(j["t_h"], j["total"] * 1e3, "--", label="joint optimum: avoidance + return", lw=1.5)
    ax.semilogy(j["t_h"], j["avoid"] * 1e3, ":", label="joint optimum: its avoidance burn", lw=1.2)
    ax.set_title("Avoidance and return delta-v, CDM 38771 / 30802 (cara-pc), Pc <= 1e-4")
    ax.set_xlabel("avoidance burn time before TCA [h]")
    ax.set_ylabel("delta-v [mm/s]")
    ax.grid(True, which="both", alpha=0.3)
    ax.invert_xaxis()
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "restitution-cdm.png", dpi=110)
    plt.close(fig)
    saving = 100 * (1 - j["total"] / a["total"])
    print(f"joint saving over {len(saving)} burn times: median {np.median(saving):.3f}%, "
          f"max {saving.max():.3f}% at {a['t_h'][int(np.argmax(saving))]:g} h, min {saving.min():.3g}%; "
          f"largest Pc after a joint burn {j['pc'].max():.6g}")
    print("| lead [h] | avoidance-only dv [mm/s] | its return [mm/s] | total [mm/s] | return / avoidance "
          "| joint: avoidance [mm/s] | joint: return [mm/s] | joint total [mm/s] | joint saves |")
    print("|---|---|---|---|---|---|---|---|---|")
    for hours in TABLE_HOURS:
        av, rt, tt = (at(a, hours, key) * 1e3 for key in ("avoid", "ret", "total"))
        jav, jrt, jtt = (at(j, hours, key) * 1e3 for key in ("avoid", "ret", "total"))
        print(f"| {hours:g} | {av:.4g} | {rt:.4g} | {tt:.4g} | {rt / av:.3g} | {jav:.4g} | {jrt:.4g} | {jtt:.4g} "
              f"| {100 * (1 - jtt / tt):.2f}% |")


if __name__ == "__main__":
    if len(sys.argv) == 5 and sys.argv[1] == "--cdm":
        main_cdm(*sys.argv[2:])
    elif len(sys.argv) == 4:
        main(*sys.argv[1:])
    else:
        raise SystemExit(__doc__)
