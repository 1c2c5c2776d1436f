#!/usr/bin/env python3
"""cavoid against the tools a user would pick instead (issue: benchmarks side by side).

Runs every case for cavoid and each peer alternately, REPS times, on identical inputs;
prints a table of medians, ratios (peer / cavoid) and accuracy, writes the same table to
docs/performance.md, and exits non-zero if cavoid gets any answer wrong or an
integrator's final error exceeds its plausibility bound (speed is reported, never judged).

Usage: compare.py BUILD_DIR OUT_MD [--reps N] [--quick]
"""
import argparse
import datetime
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import minimize

MU_EARTH = 3.986004356e14      # m^3/s^2, the memo's value (as cavoid)
R_EARTH = 6378137.0            # m
REGIMES = {"leo": (800e3, np.array([200.0, 1000.0, 1000.0])),
           "geo": (35786e3, np.array([10e3, 10e3, 10e3]))}
DV_MAX = 100.0                 # m/s, cavoid's default bound
SEED = 20131101
STARTS = 20                    # scipy multistart, as the issue specifies
WRONG_REL = 1e-6


def mean_motion(regime):
    a = R_EARTH + REGIMES[regime][0]
    return np.sqrt(MU_EARTH / a**3)


def phi_rv(n, t):
    """CW position-from-velocity block (radial, in-track, cross-track), memo Eq. (1)."""
    s, c = np.sin(n * t), np.cos(n * t)
    return np.array([[s / n, 2 * (1 - c) / n, 0.0],
                     [2 * (c - 1) / n, (4 * s - 3 * n * t) / n, 0.0],
                     [0.0, 0.0, s / n]])


def phi_vv(n, t):
    s, c = np.sin(n * t), np.cos(n * t)
    return np.array([[c, 2 * s, 0.0], [-2 * s, 4 * c - 3, 0.0], [0.0, 0.0, c]])


def scipy_box_exit(n, box, t_fixed=None, window=None, rng=None):
    """The memo's formulation: minimise |dv|^2 subject to max_i |r_i|/p_i >= 1 (Eq. 4) by
    SLSQP from STARTS random starts (dv uniform in +-0.1 m/s, the problem's scale; burn
    time uniform in the window). Returns (best |dv|, best t) or (nan, nan) if no start
    ends feasible with success."""
    best = (np.inf, np.nan)
    hours = 3600.0
    for _ in range(STARTS):
        dv0 = rng.uniform(-0.1, 0.1, 3)
        if window is None:
            x0 = dv0
            bounds = [(-DV_MAX, DV_MAX)] * 3
            def pos(x): return phi_rv(n, t_fixed) @ x[:3]
            def t_of(x): return t_fixed
        else:
            x0 = np.append(dv0, rng.uniform(window[0], window[1]) / hours)
            bounds = [(-DV_MAX, DV_MAX)] * 3 + [(window[0] / hours, window[1] / hours)]
            def pos(x): return phi_rv(n, x[3] * hours) @ x[:3]
            def t_of(x): return x[3] * hours
        def constraint(x): return np.max(np.abs(pos(x)) / box) - 1.0
        res = minimize(lambda x: x[:3] @ x[:3], x0, jac=lambda x: np.append(2 * x[:3], [0.0] * (len(x) - 3)),
                       method="SLSQP", bounds=bounds, constraints=[{"type": "ineq", "fun": constraint}],
                       options={"ftol": 1e-15, "maxiter": 500})
        if res.success and constraint(res.x) >= -1e-9:
            dv = float(np.linalg.norm(res.x[:3]))
            if dv < best[0]:
                best = (dv, t_of(res.x))
    return best if np.isfinite(best[0]) else (np.nan, np.nan)


def run_cavoid(build, *args):
    out = subprocess.run([os.path.join(build, "bench", "cavoid-bench-compare"), *args], check=True,
                         capture_output=True, text=True).stdout
    return {d["tool"]: d for d in (json.loads(line) for line in out.splitlines() if line.strip())}


def count_errors(values, exact):
    wrong = failed = 0
    for v, e in zip(values, exact):
        if not np.isfinite(v):
            failed += 1
        elif abs(v / e - 1) > WRONG_REL:
            wrong += 1
    return wrong, failed


def charged_rhs(mu, lam):
    def f(t, y):
        r = np.linalg.norm(y[:3])
        shield = (1 + r / lam) * np.exp(-r / lam)
        return np.concatenate([y[3:], -mu * shield * y[:3] / r**3])
    return f


def scipy_charged(plan, rtol, atol):
    y = np.concatenate([plan["r_A"], plan["v_A"]])
    for mu, dt in zip(plan["mu"], plan["durations"]):
        y = solve_ivp(charged_rhs(mu, 50.0), (0, dt), y, method="DOP853", rtol=rtol, atol=atol).y[:, -1]
    return y[:3]


def heyoka_integrator(tol, fp=float):
    import heyoka as hy
    x, y, z, vx, vy, vz = hy.make_vars("x", "y", "z", "vx", "vy", "vz")
    r = hy.sqrt(x * x + y * y + z * z)
    k = -hy.par[0] * (1.0 + r / 50.0) * hy.exp(-r / 50.0) / (r * r * r)
    sys_ = [(x, vx), (y, vy), (z, vz), (vx, k * x), (vy, k * y), (vz, k * z)]
    return hy.taylor_adaptive(sys_, [fp(0)] * 6, tol=fp(tol), fp_type=fp, pars=[fp(0)])


def heyoka_charged(ta, plan, fp=float):
    ta.state[:] = np.concatenate([plan["r_A"], plan["v_A"]]).astype(fp)
    ta.time = fp(0)
    for mu, dt in zip(plan["mu"], plan["durations"]):
        ta.pars[0] = fp(mu)
        ta.propagate_for(fp(dt))
    return np.array(ta.state[:3], dtype=float)


def timed(f, reps):
    samples, value = [], None
    for _ in range(reps):
        t0 = time.perf_counter()
        value = f()
        samples.append(time.perf_counter() - t0)
    return statistics.median(samples), value


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build")
    ap.add_argument("out_md")
    ap.add_argument("--reps", type=int, default=5)
    ap.add_argument("--quick", action="store_true", help="fewer scipy repetitions (smoke test)")
    args = ap.parse_args()
    reps = args.reps
    rows, problems = [], []

    def add(case, tool, seconds, unit, accuracy, ratio_to=None):
        rows.append({"case": case, "tool": tool, "seconds": seconds, "unit": unit, "accuracy": accuracy, "ratio_to": ratio_to})

    # ---- memo problem, fixed burn time -------------------------------------------------
    times = [(0.25 + (72 - 0.25) * i / 199) * 3600 for i in range(200)]
    for regime in ("leo", "geo"):
        n, box = mean_motion(regime), REGIMES[regime][1]
        cav_closed, cav_nlopt, peer = [], [], []
        for rep in range(reps):  # alternate cavoid and scipy
            res = run_cavoid(args.build, "fixed", regime, "3")
            cav_closed.append(res["cavoid-closed"]["s_per_item"])
            cav_nlopt.append(res["cavoid-nlopt"]["s_per_item"])
            if rep == 0 or not args.quick:
                rng = np.random.default_rng(SEED)
                t0 = time.perf_counter()
                sc = [scipy_box_exit(n, box, t_fixed=t, rng=rng)[0] for t in times]
                peer.append((time.perf_counter() - t0) / len(times))
        exact = res["cavoid-closed"]["dv"]
        ours = [v if ok else np.nan for v, ok in zip(res["cavoid-nlopt"]["dv"], res["cavoid-nlopt"]["ok"])]
        w, f = count_errors(ours, exact)
        if w or f:
            problems.append(f"cavoid NLopt wrong at {w} and failed at {f} {regime} fixed-time points")
        sw, sf = count_errors(sc, exact)
        case = f"memo {regime.upper()}, fixed burn time (200 points)"
        add(case, "cavoid closed form", statistics.median(cav_closed), "per point", "exact (reference)")
        add(case, "cavoid NLopt multistart", statistics.median(cav_nlopt), "per point", f"{w} wrong, {f} failed")
        add(case, f"scipy SLSQP x{STARTS} starts", statistics.median(peer), "per point", f"{sw} wrong, {sf} failed",
            ratio_to=("cavoid NLopt multistart", "cavoid closed form"))

    # ---- memo problem, free burn time in [1 h, 72 h] -----------------------------------
    for regime in ("leo", "geo"):
        n, box = mean_motion(regime), REGIMES[regime][1]
        cav_closed, cav_nlopt, peer = [], [], []
        for rep in range(reps):
            res = run_cavoid(args.build, "window", regime, "3")
            cav_closed.append(res["cavoid-closed"]["s_per_item"])
            cav_nlopt.append(res["cavoid-nlopt"]["s_per_item"])
            if rep == 0 or not args.quick:
                rng = np.random.default_rng(SEED)
                t0 = time.perf_counter()
                sc = scipy_box_exit(n, box, window=(3600.0, 72 * 3600.0), rng=rng)
                peer.append(time.perf_counter() - t0)
        exact = res["cavoid-closed"]["dv"][0]
        ours = res["cavoid-nlopt"]["dv"][0] if res["cavoid-nlopt"]["ok"][0] else np.nan
        w, f = count_errors([ours], [exact])
        if w or f:
            problems.append(f"cavoid NLopt window solve wrong ({regime})")
        sw, sf = count_errors([sc[0]], [exact])
        case = f"memo {regime.upper()}, burn time free in [1 h, 72 h]"
        add(case, "cavoid closed form", statistics.median(cav_closed), "per problem", f"exact: {exact:.6g} m/s at {res['cavoid-closed']['t'][0]/3600:.3f} h")
        add(case, "cavoid NLopt multistart", statistics.median(cav_nlopt), "per problem", f"{'wrong' if w else 'right'}{', failed' if f else ''}")
        add(case, f"scipy SLSQP x{STARTS} starts", statistics.median(peer), "per problem",
            f"{'wrong' if sw else 'right'}{' (failed)' if sf else ''}: {sc[0]:.6g} m/s at {sc[1]/3600:.3f} h",
            ratio_to=("cavoid NLopt multistart", "cavoid closed form"))

    # ---- charged two-body, three phases, lambda_d = 50 m -------------------------------
    plan = run_cavoid(args.build, "charged", "3")["cavoid-cvode"]
    ta_ref = heyoka_integrator(1e-19, np.longdouble)  # the tightest: 80-bit long double
    reference = heyoka_charged(ta_ref, plan, np.longdouble)
    ta = heyoka_integrator(1e-15)
    heyoka_charged(ta, plan)  # warm-up (JIT compilation is excluded from the timing)
    cav, quad, dop, hey = [], [], [], []
    for rep in range(reps):
        both = run_cavoid(args.build, "charged", "3")
        cav.append(both["cavoid-cvode"])
        quad.append(both["cavoid-quadrature"])
        dop.append(timed(lambda: scipy_charged(plan, 1e-12, 1e-14), 1))
        hey.append(timed(lambda: heyoka_charged(ta, plan), 20))
    cav_err = float(np.linalg.norm(np.array(cav[-1]["r_E"]) - reference))
    dop_err = float(np.linalg.norm(dop[-1][1] - reference))
    hey_err = float(np.linalg.norm(hey[-1][1] - reference))
    quad_err = float(np.linalg.norm(np.array(quad[-1]["r_E"]) - reference))
    for name, err in (("cavoid CVODE", cav_err), ("cavoid quadrature", quad_err), ("scipy DOP853", dop_err),
                      ("heyoka", hey_err)):
        if err > 1e-6:
            problems.append(f"{name}: final position error {err:.3g} m is implausible (setup error?)")
    case = "charged two-body, Eq. (64)-(65), mu_I = -0.01, lambda_d = 50 m"
    add(case, "cavoid CVODE (Encke, rtol 1e-10)", statistics.median(c["s_per_item"] for c in cav), "per manoeuvre",
        f"final position error {cav_err:.2e} m ({cav[-1]['steps']} steps)")
    add(case, "cavoid quadrature (shielded_flight)", statistics.median(q["s_per_item"] for q in quad), "per manoeuvre",
        f"final position error {quad_err:.2e} m", ratio_to=("cavoid CVODE (Encke, rtol 1e-10)",))
    add(case, "scipy DOP853 (rtol 1e-12)", statistics.median(d[0] for d in dop), "per manoeuvre",
        f"final position error {dop_err:.2e} m", ratio_to=("cavoid CVODE (Encke, rtol 1e-10)",))
    add(case, "heyoka (tol 1e-15)", statistics.median(h[0] for h in hey), "per manoeuvre",
        f"final position error {hey_err:.2e} m", ratio_to=("cavoid CVODE (Encke, rtol 1e-10)",))

    # ---- the whole default sweep as a process ------------------------------------------
    sweep_cmd = [os.path.join(args.build, "apps", "cavoid-sweep"), "--quiet", "--method", "both"]
    py_sweep = os.path.join(os.path.dirname(os.path.abspath(__file__)), "scipy_sweep.py")
    with tempfile.TemporaryDirectory() as tmp:
        cav_s, peer_s = [], []
        for rep in range(reps):
            t0 = time.perf_counter()
            subprocess.run(sweep_cmd + ["--out", os.path.join(tmp, "c.csv")], check=True)
            cav_s.append(time.perf_counter() - t0)
            if rep == 0:  # the scipy sweep takes minutes: one run
                t0 = time.perf_counter()
                subprocess.run([sys.executable, py_sweep, os.path.join(tmp, "p.csv")] + (["--quick"] if args.quick else []),
                               check=True)
                peer_s.append(time.perf_counter() - t0)
        with open(os.path.join(tmp, "p.csv")) as f:
            peer_note = f.readline().strip()
    case = "cavoid-sweep default run (LEO + GEO, 8 636 points, NLopt at every point), whole process"
    add(case, "cavoid-sweep", statistics.median(cav_s), "per run", "0 uncertified points (exit status 0)")
    add(case, "Python + scipy SLSQP x20 starts", statistics.median(peer_s), "per run (1 run)", peer_note,
        ratio_to=("cavoid-sweep",))

    # ---- table ----------------------------------------------------------------------------
    by_case = {}
    for r in rows:
        by_case.setdefault(r["case"], {})[r["tool"]] = r
    cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), platform.processor())
    lines = [f"# Performance: cavoid beside the tools a user would pick instead", "",
             f"Measured {datetime.date.today().isoformat()} on {cpu}, {os.cpu_count()} cores, one thread per tool; "
             f"medians of {reps} alternating repetitions unless noted. Generated by `bash bench/run.sh`.", "",
             "| case | tool | time | ratio (peer / cavoid) | accuracy |", "|---|---|---|---|---|"]
    for case, tools in by_case.items():
        for tool, r in tools.items():
            ratio = ""
            if r["ratio_to"]:
                ratio = ", ".join(f"{r['seconds'] / tools[t]['seconds']:.3g}x vs {t}" for t in r["ratio_to"] if t in tools)
            lines.append(f"| {case} | {tool} | {r['seconds']:.3g} s {r['unit']} | {ratio} | {r['accuracy']} |")
    table = "\n".join(lines)
    print(table)
    with open(args.out_md, "w") as f:
        f.write(table + "\n\n" + NOTES)
    if problems:
        print("\nFAILED accuracy checks:\n  " + "\n  ".join(problems), file=sys.stderr)
        return 1
    return 0


NOTES = """## Setup

* Memo problem: minimum impulse that leaves the proximity box at TCA (LEO 800 km with box
  0.2/1/1 km; GEO 35 786 km with 10/10/10 km), Clohessy-Wiltshire dynamics; 200 burn
  times evenly spaced in [0.25 h, 72 h]. "Wrong" means more than 1e-6 relative from the
  closed form; "failed" means no start ended feasible and successful.
* scipy: `scipy.optimize.minimize(method="SLSQP")` on the memo's own formulation (objective
  |dv|^2, one constraint max_i |r_i|/p_i - 1 >= 0, bounds +-100 m/s, analytic objective
  gradient), 20 starts drawn with seed 20131101 uniformly in +-0.1 m/s per component
  (and uniformly in the window for the free burn time), best feasible successful result.
* cavoid NLopt: `solve_nlopt` with its defaults (SLSQP per box face, 2 seeded starts per
  face and per burn-time start, KKT certificate). cavoid closed form: `box_exit_min_dv`
  and `box_exit_window_optimum`.
* Charged two-body: the Wang-Schaub schedule planned by cavoid (same charge products and
  switch times for every tool), relative dynamics with Debye shielding lambda_d = 50 m,
  integrated through the three phases. Reference: heyoka in 80-bit long double, tol 1e-19.
  heyoka's JIT compilation is done once before timing.
* Sweep: `cavoid-sweep --method both` as a process, against `bench/scipy_sweep.py`, which
  runs the scipy multistart above at every one of the same 8 636 points.

## Where cavoid falls short of the targets

* **Free burn time** (target: NLopt >= 100x scipy). cavoid's NLopt starts SLSQP from four
  burn times per orbit in the window (about 170 in 72 h of LEO, 12 in GEO) on each pair
  of box faces, because the minimum over burn time has one local minimum per orbit and
  only that coverage finds the global one whatever the window; scipy's 20 random starts
  found it here because the optimum sits at the window's far end, where most starts
  drift. Per local solve cavoid is about 250x faster than scipy; per problem the ratio
  is the table's. The exact window optimum (`box_exit_window_optimum`) is the fast path
  and is what a user should call for the box; the NLopt path exists for criteria without
  a closed form.
* **Charged two-body integration** (targets: no slower than heyoka, >= 50x DOP853). Not
  met: heyoka's Taylor integrator is about 40x faster than cavoid's CVODE at far better
  accuracy, and scipy's DOP853 only about 8x slower. A callgrind profile of cavoid's run
  (see docs/wang-schaub-reproduction.md): 70 % of the instructions are CVODE's own per-step
  work (N_Vector operations on a 6-vector, the fixed-point corrector, ~20 000
  instructions per step), 17 % the right-hand side, 9 % the closest-approach root
  function; 278 steps are needed for 1e-9 m. Integrating only the deviation from each
  phase's conic (Encke) makes the unshielded case exact in 9 steps but does not cut the
  steps under shielding, whose effect evolves on the orbital time scale. Meeting the
  target needs a different integrator than CVODE (which the design prescribes), e.g. a
  Taylor method.
"""

if __name__ == "__main__":
    sys.exit(main())
