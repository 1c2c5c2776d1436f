"""2-D Pc and the Pc-sized manoeuvre: CARA's values for the shared CDMs, a NumPy polar
quadrature of the Gaussian over the disk, the vectorised kernel against single calls, the
exact planner against NLopt on the PcCriterion, and the burn checked in NumPy."""

import csv
import pathlib

import numpy as np
import pytest

import cavoid

ROOT = pathlib.Path(__file__).resolve().parents[2]
DATA = ROOT / "data" / "cdm"
XML = DATA / "fixtures" / "xml" / "000038771_conj_000030802_20201216_182131_20201215_171306.xml"
# CARA: its values vary by about 1e-8 relative between MATLAB versions (cara-pc/README).
CARA_REL = 1e-8
# The NumPy midpoint rule below (800 x 800 polar cells over a 10 m disk in a ~100 m
# Gaussian): error O(h^2) ~ 1e-6 relative.
POLAR_REL = 1e-5
# Exact planner (certificate gap 1e-7) against NLopt (KKT 1e-6): the C++ tests use 1e-6.
PLANNERS_REL = 1e-6


@pytest.fixture(scope="module")
def conj():
    return cavoid.conjunction_from_cdm(cavoid.read_cdm_file(str(XML)))


def np_pc_polar(miss, cov, hbr, n=800):
    """Midpoint rule in polar coordinates over the disk: the Gaussian density N(miss, cov)."""
    r = (np.arange(n) + 0.5) / n * hbr
    th = (np.arange(n) + 0.5) / n * 2 * np.pi
    rr, tt = np.meshgrid(r, th, indexing="ij")
    pts = np.stack([rr * np.cos(tt), rr * np.sin(tt)], axis=-1) - miss
    inv = np.linalg.inv(cov)
    q = np.einsum("...i,ij,...j->...", pts, inv, pts)
    dens = np.exp(-0.5 * q) / (2 * np.pi * np.sqrt(np.linalg.det(cov)))
    return float(np.sum(dens * rr) * (hbr / n) * (2 * np.pi / n))


def test_pc_against_numpy_quadrature(conj):
    hbr = cavoid.resolve_hard_body_radius(conj)
    assert hbr.source == "comment" and hbr.hbr_m == 10.0
    g = cavoid.encounter_geometry(conj)
    r = cavoid.pc_2d(g.miss_m, g.covariance_m2, hbr.hbr_m)
    assert r.converged
    assert r.pc == pytest.approx(np_pc_polar(g.miss_m, g.covariance_m2, hbr.hbr_m), rel=POLAR_REL)
    assert r.log_pc == pytest.approx(np.log(r.pc), rel=1e-14)
    c = cavoid.conjunction_pc(conj, hbr.hbr_m)
    assert c.pc.pc == r.pc


def test_kernel_vectorised_equals_single_calls(conj):
    g = cavoid.encounter_geometry(conj)
    kernel = cavoid.Pc2dKernel(g.covariance_m2, 10.0)
    misses = g.miss_m + np.random.default_rng(7).normal(scale=200.0, size=(50, 2))
    pc, log_pc = kernel.pc(misses)
    assert pc.shape == (50,)
    for k in range(0, 50, 7):
        single = cavoid.pc_2d(misses[k], g.covariance_m2, 10.0)
        assert pc[k] == single.pc and log_pc[k] == single.log_pc
    with pytest.raises(cavoid.InvalidArgument):
        kernel.pc(np.zeros((4, 3)))
    with pytest.raises(cavoid.InvalidArgument):
        cavoid.pc_2d(g.miss_m, g.covariance_m2, -1.0)


def test_cara_expected_pc():
    with open(DATA / "cara-pc" / "expected.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    for row in rows:
        conj = cavoid.read_conjunction(str(DATA / "cara-pc" / row["file"]))
        hbr = cavoid.resolve_hard_body_radius(conj).hbr_m
        noadj = cavoid.conjunction_pc(conj, hbr, cavoid.MissConvention.cara_pc_circle)
        tca = cavoid.conjunction_pc(conj, hbr, cavoid.MissConvention.projected)
        assert noadj.pc.pc == pytest.approx(float(row["Pc2D_NoAdj"]), rel=CARA_REL), row["file"]
        assert tca.pc.pc == pytest.approx(float(row["Pc2D"]), rel=CARA_REL), row["file"]


def test_exact_burn_checked_in_numpy_and_against_nlopt(conj):
    req = cavoid.AvoidanceRequirement.pc_at_most(1e-5)
    problem = cavoid.AvoidanceProblem(conj, 10.0, req, 1)
    assert problem.burn_needed()
    planner = cavoid.ExactAvoidancePlanner(problem)
    t = 3 * 3600.0
    burn = planner.plan_at(t)
    assert burn.status == cavoid.AvoidanceStatus.ok, burn.message
    # The miss after the burn is m0 + A(t) dv (NumPy), and its Pc is at the requirement.
    miss = problem.miss_before_m() + problem.miss_from_impulse(t) @ burn.dv_rtn_mps
    np.testing.assert_allclose(miss, burn.miss_after_m, rtol=1e-12, atol=1e-9)
    g = problem.geometry()
    assert cavoid.pc_2d(miss, g.covariance_m2, 10.0).pc == pytest.approx(1e-5, rel=1e-6)
    nl = cavoid.solve_avoidance_nlopt(problem, cavoid.BurnWindow.at(t))
    assert nl.status == cavoid.SolveStatus.ok, nl.message
    assert nl.dv_norm_mps == pytest.approx(burn.dv_norm_mps, rel=PLANNERS_REL)
    # The same through the generic planner: PcCriterion with the problem's CW model.
    crit = cavoid.PcCriterion(problem)
    again = cavoid.solve_nlopt(problem.model(), crit, cavoid.ImpulsiveProblem(cavoid.BurnWindow.at(t)))
    assert again.dv_norm_mps == pytest.approx(burn.dv_norm_mps, rel=PLANNERS_REL)


def test_plan_many_and_sweep(conj):
    problem = cavoid.AvoidanceProblem(conj, 10.0, cavoid.AvoidanceRequirement.pc_at_most(1e-5), 1)
    planner = cavoid.ExactAvoidancePlanner(problem)
    t = np.array([1800.0, 3600.0, 7200.0])
    many = planner.plan_at_many(t)
    for k in range(3):
        assert many["dv_norm_mps"][k] == planner.plan_at(float(t[k])).dv_norm_mps
    prop = cavoid.PropellantModel(cavoid.find_thruster("monopropellant"), 100.0)
    sweep = cavoid.sweep_avoidance(planner, cavoid.BurnWindow(1800.0, 7200.0), 1800.0, prop)
    np.testing.assert_array_equal(sweep["t_before_tca_s"], [7200.0, 5400.0, 3600.0, 1800.0])
    ve = prop.thruster.exhaust_velocity_max_mps()
    np.testing.assert_allclose(sweep["propellant_kg"], -100.0 * np.expm1(-sweep["dv_norm_mps"] / ve), rtol=1e-12)
    best = planner.best_in(cavoid.BurnWindow(1800.0, 7200.0), 60.0)
    assert best.dv_norm_mps <= sweep["dv_norm_mps"].min() * (1 + 1e-9)
    assert planner.boundary_m().shape[1] == 2


def test_planner_keeps_problem_alive(conj):
    planner = cavoid.ExactAvoidancePlanner(
        cavoid.AvoidanceProblem(conj, 10.0, cavoid.AvoidanceRequirement.pc_at_most(1e-5), 1))
    import gc

    gc.collect()
    assert planner.plan_at(3600.0).status == cavoid.AvoidanceStatus.ok
