#!/usr/bin/env python3
"""The Pc-sized minimum-dv problem (docs/conjunction.md) formulated with scipy, beside cavoid's exact plan.

At a fixed burn time t before TCA the burn dv [m/s] (manoeuvring object's RTN frame) moves the
encounter-plane miss vector to m0 + A(t) dv. Minimise |dv| subject to Pc(m0 + A dv) <= max_pc,
with
  * Pc by scipy.integrate.quad, Foster style: in the eigenframe of the 2x2 covariance,
    Pc = int_{-R}^{R} N(x; m_x, s_x) [Phi((h - m_y)/s_y) - Phi((-h - m_y)/s_y)] dx,
    h = sqrt(R^2 - x^2), epsrel 1e-10, epsabs 0;
  * scipy.optimize.minimize(method="SLSQP"): objective |x|^2 in mm/s (x = 1000 dv: SLSQP's
    tolerances are absolute, and dv is ~1e-3 m/s), analytic objective gradient, constraint
    ln(max_pc) - ln(Pc) >= 0 with SLSQP's finite-difference gradient, ftol 1e-12, from STARTS
    seeded random starts (each component uniform in +-5 mm/s, the problem's scale); the best
    feasible successful result.
A(t), m0, the covariance, HBR and max_pc are cavoid's (`cavoid-bench-conjunction --json`), so
both sides solve the same linearised problem; only the solver differs.

Usage: scipy_min_dv.py CAVOID_JSONL OUT_JSON [--quick]
(also a module: compare.py uses pc_foster for the per-conjunction Pc timing).
"""
import argparse
import json
import statistics
import sys
import time

import numpy as np
from scipy.integrate import quad
from scipy.optimize import minimize
from scipy.special import ndtr

STARTS = 5
SEED = 20131101
START_SCALE_MMPS = 5.0
FEASIBLE_LOG_TOL = 1e-9      # ln(Pc / max_pc) allowed above 0 for a start to count as feasible


def _interval(a, b):
    """Phi(b) - Phi(a), a <= b, without cancellation in the upper tail."""
    return ndtr(b) - ndtr(a) if a < 0 else ndtr(-a) - ndtr(-b)


def pc_foster(miss_m, covariance_m2, hbr_m, epsrel=1e-10):
    """2-D Pc by scipy quad over the hard-body disk (see the module docstring)."""
    evals, axes = np.linalg.eigh(np.asarray(covariance_m2, dtype=float))
    sx, sy = np.sqrt(evals)
    mx, my = axes.T @ np.asarray(miss_m, dtype=float)
    r = float(hbr_m)

    def integrand(x):
        h = np.sqrt(max(r * r - x * x, 0.0))
        return np.exp(-0.5 * ((x - mx) / sx) ** 2) / (sx * np.sqrt(2 * np.pi)) * _interval((-h - my) / sy, (h - my) / sy)

    value, _ = quad(integrand, -r, r, epsabs=0.0, epsrel=epsrel, limit=200)
    return value


def min_dv_scipy(a, m0, covariance_m2, hbr_m, max_pc, rng, starts=STARTS):
    """Best feasible SLSQP result over `starts` seeded starts: (|dv| [m/s], dv, pc, successes, Pc evaluations)."""
    a, m0 = np.asarray(a, dtype=float), np.asarray(m0, dtype=float)
    log_max = np.log(max_pc)
    count = [0]

    def constraint(x):
        count[0] += 1
        pc = pc_foster(m0 + a @ (1e-3 * x), covariance_m2, hbr_m)
        return log_max - np.log(max(pc, 1e-300))

    best, best_x, ok = np.inf, None, 0
    for _ in range(starts):
        x0 = rng.uniform(-START_SCALE_MMPS, START_SCALE_MMPS, 3)
        res = minimize(lambda x: x @ x, x0, jac=lambda x: 2 * x, method="SLSQP",
                       constraints=[{"type": "ineq", "fun": constraint}], options={"ftol": 1e-12, "maxiter": 200})
        if res.success and constraint(res.x) >= -FEASIBLE_LOG_TOL:
            ok += 1
            if np.linalg.norm(res.x) < best:
                best, best_x = float(np.linalg.norm(res.x)), res.x
    if best_x is None:
        return float("nan"), [float("nan")] * 3, float("nan"), 0, count[0]
    dv = 1e-3 * best_x
    return 1e-3 * best, dv.tolist(), pc_foster(m0 + a @ dv, covariance_m2, hbr_m), ok, count[0]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("cavoid_jsonl")
    ap.add_argument("out_json")
    ap.add_argument("--quick", action="store_true", help="one timing repetition instead of three")
    args = ap.parse_args()
    reps = 1 if args.quick else 3
    records = [json.loads(line) for line in open(args.cavoid_jsonl) if line.strip()]
    problem = next(r for r in records if r["kind"] == "plan_problem")
    plans = [r for r in records if r["kind"] == "plan"]
    cov, hbr, max_pc, m0 = problem["covariance_m2"], problem["hbr_m"], problem["max_pc"], problem["m0_m"]
    out = {"file": problem["file"], "starts": STARTS, "pc_before_scipy": pc_foster(m0, cov, hbr), "rows": []}
    for p in plans:
        samples = []
        for _ in range(reps):
            rng = np.random.default_rng(SEED)  # the same starts every repetition
            t0 = time.thread_time()
            dv, dv_vec, pc_after, ok, n_pc = min_dv_scipy(p["A_m_per_mps"], m0, cov, hbr, max_pc, rng)
            samples.append(time.thread_time() - t0)
        row = {"t_before_tca_s": p["t_before_tca_s"], "dv_mps": dv, "dv_rtn_mps": dv_vec, "pc_after": pc_after,
               "successful_starts": ok, "pc_evaluations": n_pc, "s_per_burn_time": statistics.median(samples),
               "cavoid_dv_mps": p["dv_mps"], "dv_rel_diff": dv / p["dv_mps"] - 1 if p["dv_mps"] > 0 else None}
        out["rows"].append(row)
        print(f"scipy_min_dv.py: t = {p['t_before_tca_s'] / 3600:g} h: dv {dv:.9g} m/s (cavoid {p['dv_mps']:.9g}), "
              f"{row['s_per_burn_time']:.3g} s, {ok}/{STARTS} starts ok", file=sys.stderr)
    with open(args.out_json, "w") as f:
        json.dump(out, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
