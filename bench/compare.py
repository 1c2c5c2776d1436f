#!/usr/bin/env python3
"""cavoid against the tools a user would pick instead (issue: benchmarks side by side).

Runs every case for cavoid and each peer alternately, REPS times, on identical inputs;
prints a table of medians, ratios (peer / cavoid) and accuracy, writes the same table to
docs/performance.md, and exits non-zero if cavoid gets any answer wrong or an
integrator's final error exceeds its plausibility bound (speed is reported, never judged).

The section "Collision probability and Pc-sized manoeuvres" compares cavoid's 2-D
Pc and minimum-dv planner with Orekit's 2-D Pc methods (bench/orekit_pc.py, skipped with a
note when orekit-jpype or Java is missing) and a scipy formulation (bench/scipy_min_dv.py).

Usage: compare.py BUILD_DIR OUT_MD [--reps N] [--quick]
"""
import argparse
import csv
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


# ---- 2-D Pc and Pc-sized manoeuvres ------------------------------------------------
BENCH_DIR = os.path.dirname(os.path.abspath(__file__))
PLAN_CDM = "000038771_conj_000030802_20201216_182131_20201215_171306.cdm"
PC_TARGET_S, PLAN_TARGET_S, SWEEP_TARGET_S, NLOPT_TARGET_S = 2e-6, 50e-6, 0.3, 500e-6
# Accuracy checks on cavoid (a failure makes compare.py exit non-zero), as in the ctest cases:
CARA_REL = 1e-8        # CARA's own values vary by ~1e-8 between MATLAB versions (cara-pc/README)
ALFANO_REL = 1e-3      # CARA's Pc2D_Foster unit test checks the Alfano cases to 1e-3 (alfano-2009/README)
TOL_1E10_REL = 1e-10   # the tolerance asked of the fast Pc: against cavoid's 1e-12 default
NLOPT_REL = 1e-6       # NLopt against the exact plan (as the box's NLopt rows, WRONG_REL)


def duration(seconds):
    if seconds is None or not np.isfinite(seconds):
        return "-"
    if seconds < 1e-3:
        return f"{seconds * 1e6:.3g} us"
    return f"{seconds * 1e3:.3g} ms" if seconds < 1 else f"{seconds:.3g} s"


def cdm_data_dir():
    """The repository's data/cdm."""
    return os.path.join(BENCH_DIR, "..", "data", "cdm")


def published_pc(cdm_dir):
    """file -> Pc published for it: CARA's Pc2D (cara-pc/expected.csv: the projected miss, as
    cavoid's default) and CARA's Pc2D_Foster unit-test values for Alfano (2009) (its README)."""
    out = {}
    with open(os.path.join(cdm_dir, "cara-pc", "expected.csv")) as f:
        for row in csv.DictReader(f):
            out[row["file"]] = (float(row["Pc2D"]), CARA_REL)
    for line in open(os.path.join(cdm_dir, "alfano-2009", "README.md")):
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 3 and cells[0].isdigit():
            out[f"AlfanoTestCase{cells[0]}.cdm"] = (float(cells[2]), ALFANO_REL)
    return out


def process_usage(cmd):
    """(wall s, user + system CPU s, exit status) of one run of cmd as a child process. (Not its
    max RSS: Linux counts the forked image of this Python process in the child's ru_maxrss.)"""
    t0 = time.perf_counter()
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - t0
    proc.returncode = os.waitstatus_to_exitcode(status)
    return wall, usage.ru_utime + usage.ru_stime, proc.returncode


def thread_seconds_per_call(f, reps, sample_s):
    calls = 1
    while True:
        t0 = time.thread_time()
        for _ in range(calls):
            f()
        if time.thread_time() - t0 >= sample_s or calls >= 1 << 20:
            break
        calls *= 2
    samples = []
    for _ in range(reps):
        t0 = time.thread_time()
        for _ in range(calls):
            f()
        samples.append((time.thread_time() - t0) / calls)
    return statistics.median(samples)


def rel(a, b):
    return a / b - 1 if b else float("nan")


def fmt_rel(x):
    if x is None:
        return "-"
    if not np.isfinite(x):
        return str(x)
    return "0" if x == 0 else f"{x:+.1e}"


def short(file):
    return file[:22] + "..." if file.endswith(".cdm") and file[0].isdigit() else file[:-4]


def conjunction_section(build, quick, problems):
    """Runs cavoid, Orekit and scipy on the shared CDMs; returns the markdown section."""
    sys.path.insert(0, BENCH_DIR)
    from scipy_min_dv import pc_foster  # noqa: E402
    cdm_dir = cdm_data_dir()
    load0 = os.getloadavg()
    flag = ["--quick"] if quick else []
    with tempfile.TemporaryDirectory() as tmp:
        jsonl = os.path.join(tmp, "cavoid.jsonl")
        with open(jsonl, "w") as f:
            subprocess.run([os.path.join(build, "bench", "cavoid-bench-conjunction"), "--json", *flag, cdm_dir],
                           check=True, stdout=f)
        records = [json.loads(line) for line in open(jsonl) if line.strip()]
        orekit_out = os.path.join(tmp, "orekit.json")
        r = subprocess.run([sys.executable, os.path.join(BENCH_DIR, "orekit_pc.py"), jsonl, orekit_out, *flag],
                           capture_output=True, text=True)
        if r.returncode == 0:
            orekit = json.load(open(orekit_out))
        else:
            orekit = {"skipped": f"bench/orekit_pc.py failed (exit {r.returncode}): {r.stderr.strip()[-300:]}"}
        if "skipped" in orekit:
            print(f"Orekit skipped: {orekit['skipped']}", file=sys.stderr)
        scipy_out = os.path.join(tmp, "scipy.json")
        subprocess.run([sys.executable, os.path.join(BENCH_DIR, "scipy_min_dv.py"), jsonl, scipy_out, *flag],
                       check=True)
        scipy_plan = json.load(open(scipy_out))
        # The whole 72 h / 60 s sweep as a process, as a user runs it.
        plan_path = os.path.join(cdm_dir, "cara-pc", PLAN_CDM)
        sweep_csv = os.path.join(tmp, "sweep.csv")
        sweep_cmd = [os.path.join(build, "apps", "cavoid-cdm"), "plan", plan_path, "--from-h", "72", "--to-h",
                     repr(60 / 3600), "--step-s", "60", "--out", sweep_csv]
        runs = [process_usage(sweep_cmd) for _ in range(3 if quick else 7)]
        if any(run[2] != 0 for run in runs):
            problems.append(f"cavoid-cdm plan sweep exited {[run[2] for run in runs]}")
        with open(sweep_csv) as f:
            sweep_rows = [line.rstrip("\n").split(",") for line in f][1:]
        sweep_ok = sum(1 for row in sweep_rows if row[9] == "ok")
        if sweep_ok != len(sweep_rows) or len(sweep_rows) != 4320:
            problems.append(f"cavoid-cdm plan sweep: {sweep_ok} of {len(sweep_rows)} rows ok (4320 expected)")
    pcs = [r for r in records if r["kind"] == "pc"]
    plans = [r for r in records if r["kind"] == "plan"]
    problem = next(r for r in records if r["kind"] == "plan_problem")
    sweep_lib = next(r for r in records if r["kind"] == "sweep")

    # scipy quad Pc on every CDM, timed from Python.
    reps, sample_s = (3, 0.02) if quick else (5, 0.05)
    scipy_pc = {}
    for c in pcs:
        def call(c=c): return pc_foster(c["miss_m"], c["covariance_m2"], c["hbr_m"])
        scipy_pc[c["file"]] = (call(), thread_seconds_per_call(call, reps, sample_s))

    # cavoid accuracy against the published values and between its own tolerances.
    published = published_pc(cdm_dir)
    for c in pcs:
        if not c["converged"]:
            problems.append(f"cavoid Pc not converged on {c['file']}")
        if c["file"] in published:
            ref, tol = published[c["file"]]
            if abs(rel(c["pc"], ref)) > tol:
                problems.append(f"cavoid Pc {c['pc']:.10g} on {c['file']} is {rel(c['pc'], ref):.2e} from {ref:.10g}")
        if abs(rel(c["pc_1e10"], c["pc"])) > TOL_1E10_REL:
            problems.append(f"cavoid Pc at 1e-10 on {c['file']} is {rel(c['pc_1e10'], c['pc']):.2e} from 1e-12's")
    for p in plans:
        if p["status"] != "ok":
            problems.append(f"cavoid exact plan at {p['t_before_tca_s']} s: {p['status']}")
        if p["nlopt_status"] != "ok" or abs(rel(p["nlopt_dv_mps"], p["dv_mps"])) > NLOPT_REL:
            problems.append(f"cavoid NLopt at {p['t_before_tca_s']} s: {p['nlopt_status']}, dv {p['nlopt_dv_mps']}"
                            f" vs exact {p['dv_mps']}")
    load1 = os.getloadavg()

    def slowest(key):
        c = max(pcs, key=lambda c: c[key])
        return c[key], short(c["file"])

    med = lambda key: statistics.median(c[key] for c in pcs)  # noqa: E731
    n_pc = len(pcs)
    within = sum(1 for c in pcs if c["s_per_call_1e10"] <= PC_TARGET_S)
    yes = lambda ok: "yes" if ok else "**no**"  # noqa: E731
    sweep_cpu = statistics.median(run[1] for run in runs)
    sweep_wall = statistics.median(run[0] for run in runs)
    plan_hours = ", ".join(f"{p['t_before_tca_s'] / 3600:g}" for p in plans)
    lines = ["## Collision probability and Pc-sized manoeuvres (`build/bench/cavoid-bench-conjunction`)", "",
             f"Every CDM of `cara-pc` (11 real CDMs, HBR from the files) and `alfano-2009` (11 cases, HBR from its "
             f"README): {n_pc} conjunctions. The manoeuvre is planned on {PLAN_CDM} (Pc "
             f"{problem['pc_before']:.3g} -> {problem['max_pc']:g}, object 1 burns). Times are CPU time: cavoid's the "
             "median of process CPU time (`std::clock`) over repeated loops; Orekit's the median of the calling "
             "thread's CPU time in a loop inside the JVM after a JIT warm-up; scipy's the calling thread's CPU "
             f"time (`time.thread_time`). Load average (1 min) {load0[0]:.2f} at the start of this section and "
             f"{load1[0]:.2f} at its end, on {os.cpu_count()} cores shared with other builds"
             f"{'; `--quick`: fewer repetitions' if quick else ''}.", "",
             "### Against the issue's targets", "",
             "| quantity | target | cavoid | met |", "|---|---|---|---|",
             f"| 2-D Pc per conjunction, relative tolerance 1e-10 ({n_pc} CDMs) | <= 2 us | median "
             f"{duration(med('s_per_call_1e10'))}, slowest {duration(slowest('s_per_call_1e10')[0])} "
             f"({slowest('s_per_call_1e10')[1]}); {within} of {n_pc} within | {yes(within == n_pc)} |",
             f"| same at cavoid's default tolerance 1e-12 | - | median {duration(med('s_per_call'))}, slowest "
             f"{duration(slowest('s_per_call')[0])} ({slowest('s_per_call')[1]}) | - |",
             f"| same, with the encounter geometry from the CDM's states (`conjunction_pc`) | - | median "
             f"{duration(med('s_per_call_with_geometry'))} | - |",
             f"| exact minimum-dv plan per burn time (`plan_at`, t = "
             f"{plan_hours} h) | <= 50 us | "
             f"{', '.join(duration(p['s_per_burn_time']) for p in plans)} | "
             f"{yes(all(p['s_per_burn_time'] <= PLAN_TARGET_S for p in plans))} |",
             f"| boundary of the Pc > threshold set (once per conjunction) | - | {duration(problem['s_boundary'])} | - |",
             f"| 72 h sweep at 60 s ({len(sweep_rows)} burn times), `cavoid-cdm plan ... --from-h 72 --to-h 0.0167 "
             f"--step-s 60` as a whole process | <= 0.3 s | {sweep_cpu:.3g} s CPU (user + system, median of "
             f"{len(runs)} runs; wall {sweep_wall:.3g} s) | "
             f"{yes(sweep_cpu <= SWEEP_TARGET_S)} |",
             f"| same sweep inside the library (`sweep_avoidance`, boundary included) | - | "
             f"{sweep_lib['s_library']:.3g} s CPU | - |",
             f"| NLopt path per burn time (`solve_avoidance_nlopt`, default starts) | <= 500 us | "
             f"{', '.join(duration(p['nlopt_s_per_burn_time']) for p in plans)} | "
             f"{yes(all(p['nlopt_s_per_burn_time'] <= NLOPT_TARGET_S for p in plans))} |", ""]

    # Pc summary per tool / method.
    lines += ["### 2-D Pc beside Orekit and scipy", ""]
    if "skipped" in orekit:
        lines += [f"Orekit: **skipped**: {orekit['skipped']}", ""]
    else:
        lines += [f"Orekit {orekit['orekit_version']} (PyPI `orekit-jpype`) on Java {orekit['java_version']}, "
                  "`ShortTermEncounter2DPOCMethod.compute(xm, ym, sigmaX, sigmaY, radius)` with cavoid's "
                  "encounter-plane miss vector and standard deviations in the covariance eigenframe (Orekit's order, "
                  "sigmaX <= sigmaY); no Orekit data context is needed. The last column feeds each method the same "
                  "conjunction with the axes the other way round (sigmaX > sigmaY: the same integral) and gives the "
                  "largest relative change of its own result. Timing: "
                  f"{orekit['timing']}.", ""]
    lines += ["| tool / method | time per call: median over CDMs | slowest | median time / cavoid's at 1e-10 | "
              "median \\|Pc / Pc_cavoid - 1\\| | largest (CDM) | exceptions | largest change with the axes swapped |",
              "|---|---|---|---|---|---|---|---|"]
    ref_t = {c["file"]: c["s_per_call_1e10"] for c in pcs}
    cav_pc = {c["file"]: c["pc"] for c in pcs}

    agree = {}  # tool -> largest |Pc / Pc_cavoid - 1| when it answered on every CDM

    def summary(name, per_file, reference=False):
        """per_file: file -> (pc or None, seconds or None, pc_swapped or None)."""
        times = [v[1] for v in per_file.values() if v[1] is not None]
        diffs = {f: abs(rel(v[0], cav_pc[f])) for f, v in per_file.items() if v[0] is not None}
        if reference:
            lines.append(f"| {name} | {duration(statistics.median(times))} | {duration(max(times))} | "
                         f"{statistics.median(per_file[f][1] / ref_t[f] for f in per_file):.3g}x | (reference) | "
                         f"(reference) | 0 of {len(per_file)} | - |")
            return
        if diffs and len(diffs) == len(per_file):
            agree[name] = max(diffs.values())
        swapped = [abs(rel(v[2], v[0])) for v in per_file.values() if v[2] is not None and v[0] is not None]
        exc = sum(1 for v in per_file.values() if v[0] is None)
        worst = max(diffs, key=diffs.get) if diffs else None
        ratios = [per_file[f][1] / ref_t[f] for f in per_file if per_file[f][1] is not None]
        lines.append(
            f"| {name} | {duration(statistics.median(times)) if times else '-'} | "
            f"{duration(max(times)) if times else '-'} | "
            f"{f'{statistics.median(ratios):.3g}x' if ratios else '-'} | "
            f"{f'{statistics.median(diffs.values()):.1e}' if diffs else '-'} | "
            f"{f'{diffs[worst]:.1e} ({short(worst)})' if worst else '-'} | {exc} of {len(per_file)} | "
            f"{f'{max(swapped):.1e}' if swapped else '-'} |")

    summary("cavoid `pc_2d`, tolerance 1e-10", {c["file"]: (c["pc_1e10"], c["s_per_call_1e10"], None) for c in pcs})
    summary("cavoid `pc_2d`, tolerance 1e-12 (default; the reference)",
            {c["file"]: (c["pc"], c["s_per_call"], None) for c in pcs}, reference=True)
    summary("scipy `quad` (Foster, epsrel 1e-10)", {f: (v[0], v[1], None) for f, v in scipy_pc.items()})
    orekit_rows = {}
    if "skipped" not in orekit:
        for name, m in orekit["methods"].items():
            if "error" in m:
                lines.append(f"| Orekit {name} | {m['error']} | | | | | | |")
                continue
            orekit_rows[name] = {row["file"]: row for row in m["rows"]}
            summary(f"Orekit {name}", {row["file"]: (row.get("pc"), row.get("s_per_call"), row.get("pc_swapped"))
                                       for row in m["rows"]})
    lines.append("")
    close = [f"{k} ({v:.1e})" for k, v in agree.items() if v <= 1e-6]
    lines += [f"Within 1e-6 of cavoid on all {n_pc} CDMs, without an exception (largest difference): "
              f"{', '.join(close) if close else 'none'}.", ""]

    # Per CDM.
    names = list(orekit_rows)
    lines += ["Per CDM: Pc / Pc_cavoid - 1 (\"exc.\": the method threw; the published values are CARA's `Pc2D` "
              "for cara-pc and CARA's Pc2D_Foster test values for Alfano, checked to 1e-8 and 1e-3 relative).", "",
              "| CDM | HBR [m] | cavoid Pc | cavoid time (1e-10) | published | scipy quad |" + "".join(f" {n} |" for n in names),
              "|---|---|---|---|---|---|" + "---|" * len(names)]
    for c in pcs:
        pub = published.get(c["file"])
        cells = [short(c["file"]), f"{c['hbr_m']:g}", f"{c['pc']:.10g}", duration(c["s_per_call_1e10"]),
                 fmt_rel(rel(c["pc"], pub[0]) if pub else None), fmt_rel(rel(scipy_pc[c["file"]][0], c["pc"]))]
        for n in names:
            row = orekit_rows[n].get(c["file"], {})
            cells.append(fmt_rel(rel(row["pc"], c["pc"])) if "pc" in row else "exc.")
        lines.append("| " + " | ".join(cells) + " |")
    lines.append("")

    # Minimum-dv burn.
    sc = {row["t_before_tca_s"]: row for row in scipy_plan["rows"]}
    lines += ["### Minimum-dv burn beside scipy", "",
              f"The same linearised problem (A(t), m0, covariance and HBR from cavoid) solved by scipy SLSQP from "
              f"{scipy_plan['starts']} seeded starts with Pc by `quad` (bench/scipy_min_dv.py). dv differences are "
              "relative to cavoid's exact plan, which lands at ln(Pc / max_pc) = -1e-12 (its margin) where the "
              "others land on the boundary itself, so differences below 1e-12 in magnitude are that margin.", "",
              "| burn time before TCA | cavoid exact: dv [m/s] | time | cavoid NLopt: dv diff | time | "
              f"scipy SLSQP x{scipy_plan['starts']}: dv diff | time | starts ok | Pc evaluations | "
              "scipy / cavoid exact |", "|---|---|---|---|---|---|---|---|---|---|"]
    for p in plans:
        s = sc.get(p["t_before_tca_s"], {})
        lines.append(
            f"| {p['t_before_tca_s'] / 3600:g} h | {p['dv_mps']:.9g} | {duration(p['s_per_burn_time'])} | "
            f"{fmt_rel(rel(p['nlopt_dv_mps'], p['dv_mps']))} | {duration(p['nlopt_s_per_burn_time'])} | "
            f"{fmt_rel(s.get('dv_rel_diff'))} | {duration(s.get('s_per_burn_time'))} | "
            f"{s.get('successful_starts', '-')} of {scipy_plan['starts']} | {s.get('pc_evaluations', '-')} | "
            f"{s['s_per_burn_time'] / p['s_per_burn_time']:.3g}x |" if s else "| - |")
    lines += ["", "Setup:", "",
              "* cavoid: `pc_2d` on the encounter-plane miss vector and covariance of `encounter_geometry` (the "
              "projected miss, which reproduces CARA's `Pc2D`); `ExactAvoidancePlanner::plan_at` timed at burn "
              "times a second apart around each listed time; NLopt is `solve_avoidance_nlopt` at a fixed burn time "
              "with its default starts and KKT certificate.",
              "* The sweep row runs the CLI a user would run, reading the CDM and writing the 4 320-row CSV; "
              "its CPU time is the child's `getrusage` (user + system).",
              "* Orekit's methods are fed what cavoid integrates; differences are the methods' own (series "
              "truncations, approximations of the disk, or their assumptions on the axes' order), not the "
              "geometry.", ""]
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build")
    ap.add_argument("out_md")
    ap.add_argument("--reps", type=int, default=5)
    ap.add_argument("--quick", action="store_true", help="fewer scipy repetitions (smoke test)")
    args = ap.parse_args()
    reps = args.reps
    rows, problems = [], []
    load_start = os.getloadavg()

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

    # ---- Pc and Pc-sized manoeuvres (its own section) ----------------------------
    conjunction_md = conjunction_section(args.build, args.quick, problems)

    # ---- table ----------------------------------------------------------------------------
    by_case = {}
    for r in rows:
        by_case.setdefault(r["case"], {})[r["tool"]] = r
    cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), platform.processor())
    lines = [f"# Performance: cavoid beside the tools a user would pick instead", "",
             f"Measured {datetime.date.today().isoformat()} on {cpu}, {os.cpu_count()} cores, one thread per tool; "
             f"medians of {reps} alternating repetitions unless noted; load average (1 min) "
             f"{load_start[0]:.2f} at the start and {os.getloadavg()[0]:.2f} at the end of the run (other builds "
             f"shared the cores). Generated by `bash bench/run.sh`{' --quick' if args.quick else ''}.", "",
             "| case | tool | time | ratio (peer / cavoid) | accuracy |", "|---|---|---|---|---|"]
    for case, tools in by_case.items():
        for tool, r in tools.items():
            ratio = ""
            if r["ratio_to"]:
                ratio = ", ".join(f"{r['seconds'] / tools[t]['seconds']:.3g}x vs {t}" for t in r["ratio_to"] if t in tools)
            lines.append(f"| {case} | {tool} | {r['seconds']:.3g} s {r['unit']} | {ratio} | {r['accuracy']} |")
    table = "\n".join(lines)
    print(table)
    charged = by_case["charged two-body, Eq. (64)-(65), mu_I = -0.01, lambda_d = 50 m"]
    quadrature_md = QUADRATURE_NOTES.format(
        date=datetime.date.today().isoformat(), load=load_start[0],
        quad=duration(charged["cavoid quadrature (shielded_flight)"]["seconds"]),
        heyoka=duration(charged["heyoka (tol 1e-15)"]["seconds"]),
        dop=duration(charged["scipy DOP853 (rtol 1e-12)"]["seconds"]), quad_err=quad_err)
    with open(args.out_md, "w") as f:
        f.write(table + "\n\n" + NOTES + "\n" + quadrature_md + "\n" + conjunction_md)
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

QUADRATURE_NOTES = """## Debye-shielded flight by quadrature (`build/bench/cavoid-bench-quadrature`)

The table above was regenerated by `bash bench/run.sh` on {date} (load average {load:.2f} at its
start: the 2 cores are shared with other builds, so every tool's wall time is inflated alike):
its "cavoid quadrature" row is the three-phase manoeuvre by quadrature, {quad} wall per
manoeuvre against heyoka's {heyoka} and scipy DOP853's {dop} on the same case, with a final
position error of {quad_err:.1e} m. The charged-two-body paragraph of "Where cavoid falls short"
above is about the CVODE path; the quadrature is what meets the target. The figures below were
measured by hand on 2026-12-14 under load 7-9 (they are kept here, not regenerated): medians of
**process CPU time** (wall time was 2-4x longer).

| case | target | measured (CPU) |
|---|---|---|
| three-phase manoeuvre, Eq. (64)-(65), lambda_d = 50 m, periapsis branch | <= 5 us | 4.1-4.5 us (179 integrand evaluations); final position 1.8e-11 m from CVODE Cowell at rtol 1e-14 |
| same, apoapsis / circular branch | - | 6.5-6.8 / 6.1-6.4 us |
| same, no shielding | - | 2.2-2.9 us; 2.6e-14 m from the conic |
| CVODE (Encke, default tolerances) on the same manoeuvre | - | 0.71-0.78 ms |
| Debye compensation at 50 m | <= 0.2 ms | 90 us through the quadrature (3 iterations); 15.2 ms through CVODE |
| 10 000-point Debye sweep (`sweep --kind debye --points 10000 --log`) | <= 0.1 s as a process | 51 ms CPU in the library; 0.05 s user, 0.17 s wall as a process |
| robust plan over [30 m, inf] | <= 20 ms | 0.40 ms (61 flights) |
"""


if __name__ == "__main__":
    sys.exit(main())
