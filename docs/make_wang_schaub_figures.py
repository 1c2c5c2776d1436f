#!/usr/bin/python3
"""Figures for docs/wang-schaub-reproduction.md from cavoid-charge's CSV output.

Usage: make_wang_schaub_figures.py DATA_DIR OUT_DIR
DATA_DIR holds: fig8.csv (sweep --kind d), fig10.csv (sweep --kind mu-I),
sim_periapsis.csv, sim_apoapsis.csv (simulate, no shielding), sim_debye.csv
(simulate --debye-m 50), sim_compensated.csv (simulate --debye-m 50 --compensate-debye),
and optionally debye_sweep.csv (sweep --kind debye --from 2 --to 5000 --points 200 --log
--compensate-debye: Fig. 11 extended over the Debye length).
"""
import csv
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def col(data, name):
    return [float(r[name]) for r in data]


def main(data_dir, out_dir):
    data, out = Path(data_dir), Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)

    # Fig. 8: charge products against the impact parameter d.
    f8 = rows(data / "fig8.csv")
    circ = [r for r in f8 if r["solution"] == "circular"]
    gen = [r for r in f8 if r["solution"] == "periapsis"]
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
    a.plot(col(circ, "d_m"), col(circ, "Q_I_uC2"), label="Q_I,c")
    a.plot(col(circ, "d_m"), [abs(q) for q in col(circ, "Q_II_uC2")], label="|Q_II,c|")
    a.axvline(5 * (15 / 35) ** 0.5, color="k", ls=":", label="d* = 3.2733 m")
    a.set_xlabel("impact parameter d [m]")
    a.set_ylabel("charge product [uC^2]")
    a.set_title("Fig. 8(a) equivalent: circular transition")
    a.legend()
    above = [r for r in gen if r["Q_II_abs_gt_Q_I"] == "1"]
    below = [r for r in gen if r["Q_II_abs_gt_Q_I"] == "0"]
    b.scatter(col(below, "d_m"), col(below, "Q_I_uC2"), s=4, label="|Q_II| <= Q_I")
    b.scatter(col(above, "d_m"), col(above, "Q_I_uC2"), s=4, label="|Q_II| > Q_I")
    b.axvline(5 * (15 / 35) ** 0.5, color="k", ls=":")
    b.set_xlabel("impact parameter d [m]")
    b.set_ylabel("Q_I [uC^2] (1 to 5 x Q_I,c)")
    b.set_title("Fig. 8(b) equivalent: general (periapsis) solutions")
    b.legend()
    fig.tight_layout()
    fig.savefig(out / "wang-schaub-fig8-charges-vs-d.png", dpi=110)
    plt.close(fig)

    # Fig. 9: ideal periapsis and apoapsis trajectories.
    fig, ax = plt.subplots(figsize=(7, 5))
    for name, style in (("sim_periapsis", "-"), ("sim_apoapsis", "--")):
        t = rows(data / f"{name}.csv")
        ax.plot(col(t, "x_m"), col(t, "y_m"), style, label=name.replace("sim_", "D at ") + " of Phase II")
    ax.plot([0], [0], "k*", ms=10, label="craft 1")
    ax.add_patch(plt.Circle((0, 0), 7, fill=False, ls=":", color="r", label="r_s = 7 m"))
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title("Fig. 9 equivalent: mu_I = -0.01 m^3/s^2, no shielding")
    ax.legend(loc="lower left", fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "wang-schaub-fig9-trajectories.png", dpi=110)
    plt.close(fig)

    # Fig. 10: J1 and J2 against |mu_I|.
    f10 = rows(data / "fig10.csv")
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
    mu = col(f10, "mu_I_abs_m3ps2")
    a.plot(mu, col(f10, "J1_uC2"), label="J1 = max(Q_I, |Q_II|)")
    a.plot(mu, col(f10, "Q_I_uC2"), ":", label="Q_I")
    a.plot(mu, [abs(q) for q in col(f10, "Q_II_uC2")], ":", label="|Q_II|")
    b.plot(mu, col(f10, "J2_uC2"), label="J2 (time-averaged)")
    for ax, title in ((a, "Fig. 10(a) equivalent: J1"), (b, "Fig. 10(b) equivalent: J2")):
        ax.set_xscale("log")
        ax.set_xlabel("|mu_I| [m^3/s^2]")
        ax.set_ylabel("[uC^2]")
        ax.set_title(title)
        ax.legend()
    a.set_ylim(0, 4 * min(col(f10, "J1_uC2")))
    fig.tight_layout()
    fig.savefig(out / "wang-schaub-fig10-costs.png", dpi=110)
    plt.close(fig)

    # Fig. 11: ideal vs Debye-shielded open loop vs compensated.
    fig, ax = plt.subplots(figsize=(7, 5))
    for name, style, label in (
        ("sim_periapsis", "--", "ideal (lambda_d = inf)"),
        ("sim_debye", "-", "same schedule, lambda_d = 50 m"),
        ("sim_compensated", "-.", "Debye-compensated schedule, lambda_d = 50 m"),
    ):
        t = rows(data / f"{name}.csv")
        ax.plot(col(t, "x_m"), col(t, "y_m"), style, label=label)
    ax.plot([0], [0], "k*", ms=10)
    ax.add_patch(plt.Circle((0, 0), 7, fill=False, ls=":", color="r"))
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title("Fig. 11 equivalent: Debye shielding")
    ax.legend(loc="lower left", fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "wang-schaub-fig11-debye.png", dpi=110)
    plt.close(fig)


def debye_sweep_figure(path, out):
    """Fig. 11 over lambda_d: the open-loop schedule's shortfall, exit angle, and the charge
    the compensated schedule needs."""
    data = rows(path)
    lam = col(data, "debye_m")
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
    axes[0].semilogx(lam, col(data, "r_min_m"), label="open-loop ideal schedule")
    axes[0].axhline(7.0, color="k", lw=0.8, ls="--", label="gamma r_s = 7 m")
    axes[0].set_ylabel("closest approach r_min [m]")
    axes[0].legend()
    axes[1].loglog(lam, col(data, "exit_angle_deg"))
    axes[1].set_ylabel("exit-direction error [deg]")
    ok = [r for r in data if r["compensated_converged"] == "1"]
    axes[2].loglog([float(r["debye_m"]) for r in ok], [float(r["extra_J2_uC2"]) for r in ok])
    axes[2].set_ylabel("compensation: extra J2 [uC^2]")
    for ax in axes:
        ax.set_xlabel("Debye length lambda_d [m]")
        ax.axvline(50.0, color="gray", lw=0.6, ls=":")
        ax.grid(True, which="both", lw=0.3)
    fig.suptitle("Eq. (64)-(65) schedule, mu_I = -0.01, flown by quadrature (the paper's Fig. 11 is lambda_d = 50 m)")
    fig.tight_layout()
    fig.savefig(out / "wang-schaub-fig11-debye-sweep.png", dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
    if (Path(sys.argv[1]) / "debye_sweep.csv").exists():
        debye_sweep_figure(Path(sys.argv[1]) / "debye_sweep.csv", Path(sys.argv[2]))
