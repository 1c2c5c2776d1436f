#!/usr/bin/env python3
"""Why cavoid's Nc3D and CARA's Pc3D_Hall differ: two quadrature checks on a rate table
written by cavoid-bench-nc-rate-table. Needs numpy and scipy (>= 1.15, for
scipy.integrate.lebedev_rule); not a test, nothing of it is in the library.

1. Sphere rule: the rate at every tabulated time from the same integrand (H21 Eqs. 14-20,
   cavoid's collision_rate) summed with a 5810-point Lebedev rule (scipy's, degree 131; the
   rule CARA's Pc3D_Hall uses by default), against cavoid's adaptive sphere integral.
2. Time rule: Pc3D_Hall integrates the rate by the trapezoid rule over an ephemeris that it
   refines (bisection next to rate peaks that drop by more than 20 % to a neighbour, and
   next to points whose trapezoid share exceeds 2 % of the sum; steps capped at 1/51 of the
   span where the rate exceeds ~2.5e-6 of its peak), from 101 points over Coppola's bounds
   (or from NEPH points over +-TL, as CARA's AlfanoTestCases_Pc3D.m sets up). The rules are
   re-implemented here from that description on cavoid's rate (a cubic spline through the
   table), and the refined trapezoid sum is compared with an adaptive integral of the same
   spline. A non-uniform trapezoid is not exact for a Gaussian peak: its error is
   sum(h_i^3 f''_i) / 12, which cancels only on a uniform grid.
Usage: nc3d_cara_quadrature.py TABLE HBR_M [--tl TL_S --neph N]"""
import argparse

import numpy as np
from scipy.integrate import lebedev_rule, quad
from scipy.interpolate import CubicSpline
from scipy.special import erfc, erfcinv


def read_table(path):
    header = {}
    for line in open(path):
        if not line.startswith("#"):
            break
        w = line.split()
        for i in range(1, len(w) - 1):
            if w[i] in ("nc", "window", "coppola", "segment"):
                header[w[i]] = [float(x) for x in w[i + 1 : i + 3 if w[i] != "nc" else i + 2]]
    return header, np.loadtxt(path)


def lebedev_rate(row, hbr, x, w, clip=1e-4):
    """dNc/dt by the Lebedev rule, same integrand and eigenvalue clip as collision_rate()."""
    ru, vu, p = row[2:5], row[5:8], row[8:44].reshape(6, 6, order="F")
    a = 0.5 * (p[:3, :3] + p[:3, :3].T)
    lam, v = np.linalg.eigh(a)
    lam = np.maximum(lam, (clip * hbr) ** 2)
    ai = v @ np.diag(1 / lam) @ v.T
    bs = p[3:, :3] @ ai
    csp = p[3:, 3:] - bs @ p[3:, :3].T
    dr = hbr * x - ru[:, None]
    md2 = np.einsum("in,ij,jn->n", dr, ai, dr)
    sig = np.sqrt(np.maximum(np.einsum("in,ij,jn->n", x, csp, x), 1e-300))
    s = np.einsum("in,in->n", x, vu[:, None] + bs @ dr) / (sig * np.sqrt(2))
    nu = sig * (np.exp(-s * s) - np.sqrt(np.pi) * s * erfc(s)) / np.sqrt(2 * np.pi)
    norm = np.exp(-0.5 * np.log((2 * np.pi) ** 3 * lam.prod()))
    return hbr * hbr * norm * np.sum(w * nu * np.exp(-0.5 * md2))


def refine_step(t, n, lo_limit, hi_limit, dt0, cut):
    """New ephemeris times for one refinement pass (empty when done)."""
    k = int(np.argmax(n))
    if (k == 0 or n[0] > cut) and t[0] > lo_limit:
        return [max(t[0] - dt0, lo_limit)]
    if (k == len(t) - 1 or n[-1] > cut) and t[-1] < hi_limit:
        return [min(t[-1] + dt0, hi_limit)]
    d = np.diff(n)
    peaks = np.where((n > 0) & (np.r_[np.inf, d] > 0) & (np.r_[-d, np.inf] > 0))[0]
    peaks = peaks[np.argsort(-n[peaks])][:4]
    new = []
    for i in peaks:
        if i > 0 and (n[i] - n[i - 1] > 0.2 * n[i] or (i < len(t) - 1 and t[i] - t[i - 1] >= 2 * (t[i + 1] - t[i]))):
            new.append(0.5 * (t[i] + t[i - 1]))
        if i < len(t) - 1 and (n[i] - n[i + 1] > 0.2 * n[i] or (i > 0 and t[i + 1] - t[i] >= 2 * (t[i] - t[i - 1]))):
            new.append(0.5 * (t[i] + t[i + 1]))
    if new:
        return new
    df = np.diff(t)
    share = np.r_[df[0], df[:-1] + df[1:], df[-1]] / 2 * n
    for i in np.where(share > 0.02 * share.sum())[0]:
        new += [0.5 * (t[j] + t[i]) for j in (i - 1, i + 1) if 0 <= j < len(t)]
    if new:
        return new
    idx = np.where(n > cut)[0]
    idx = np.r_[max(idx[0] - 1, 0), idx, min(idx[-1] + 1, len(t) - 1)]
    dtmax = (t[idx].max() - t[idx].min()) / 51
    for i in idx:
        new += [0.5 * (t[j] + t[i]) for j in (i - 1, i + 1) if 0 <= j < len(t) and abs(t[j] - t[i]) > dtmax]
    return new


def refined_trapezoid(rate, lo, hi, neph, lo_limit, hi_limit):
    t = np.linspace(lo, hi, neph)
    n = rate(t)
    g = np.sqrt(2) * erfcinv(1e-6)
    reduction = np.exp(-g * g / 2) / np.sqrt(2 * np.pi)
    dt0 = max((hi - lo) / 2, abs(lo_limit) / (250 / 3), abs(hi_limit) / (250 / 3))
    for _ in range(251):
        new = np.setdiff1d(np.unique(refine_step(t, n, lo_limit, hi_limit, dt0, n.max() * reduction)), t)
        if new.size == 0:
            break
        t = np.concatenate([t, new])
        n = np.concatenate([n, rate(new)])
        order = np.argsort(t)
        t, n = t[order], n[order]
    return np.trapezoid(n, t), t


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("table")
    ap.add_argument("hbr", type=float)
    ap.add_argument("--tl", type=float, help="initial ephemeris and limits +-TL [s] (CARA's Alfano set-up)")
    ap.add_argument("--neph", type=int, default=101)
    ap.add_argument("--no-lebedev", action="store_true")
    a = ap.parse_args()
    header, d = read_table(a.table)
    t, r = d[:, 0], d[:, 1]
    if not a.no_lebedev:
        x, w = lebedev_rule(131)
        rl = np.array([lebedev_rate(row, a.hbr, x, w) for row in d])
        print("Lebedev-5810 rate integral / cavoid rate integral - 1 = %+.2e" % (np.trapezoid(rl, t) / np.trapezoid(r, t) - 1))
    spline = CubicSpline(t, np.maximum(r, 0.0))

    def rate(s):
        return np.where((s >= t[0]) & (s <= t[-1]), np.maximum(spline(s), 0.0), 0.0)

    if a.tl:
        lo, hi, lo_limit, hi_limit = -a.tl, a.tl, -a.tl, a.tl
    else:
        seg = header.get("segment", [-np.inf, np.inf])
        lo, hi = max(header["coppola"][0], seg[0]), min(header["coppola"][1], seg[1])
        lo_limit, hi_limit = seg
    trap, grid = refined_trapezoid(rate, lo, hi, a.neph, lo_limit, hi_limit)
    exact = quad(rate, max(t[0], grid[0]), min(t[-1], grid[-1]), points=[t[np.argmax(r)]], limit=2000, epsrel=1e-10)[0]
    print("refined trapezoid (%d points) / integral - 1 = %+.2e; integral / cavoid nc - 1 = %+.1e" %
          (len(grid), trap / exact - 1, exact / header["nc"][0] - 1))


if __name__ == "__main__":
    main()
