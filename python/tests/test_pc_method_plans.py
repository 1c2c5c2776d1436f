"""The operational plans under Nc2D from Python (avoidance/pc_method_constraints.hpp,
pc_method_several.hpp, several_execution_error.hpp), each checked against a computation in
this file: the burn's states and covariance at TCA built in NumPy from the returned dv (the
transition map of the problem, the RTN-to-inertial rotation) and fed to the bound nc2d; a 1-D
scan of the fixed axis; the largest and the aggregate Pc_i recomputed; a Monte Carlo over
burn errors for the several-conjunction plan with execution error."""

import pathlib

import numpy as np
import pytest

import cavoid

ROOT = pathlib.Path(__file__).resolve().parents[2]
DATA = ROOT / "data" / "cdm"
CARA = DATA / "cara-pc" / "000020580_conj_000002017_20230613_001923_20230608_063715.cdm"
CARA_HBR_M = 10.0  # data/cdm/cara-pc/expected.csv
FIRST = DATA / "fixtures" / "xml" / "000038771_conj_000030802_20201216_182131_20201215_171306.xml"
SECOND = DATA / "fixtures" / "several" / "second_secondary.cdm"
MAX_PC = 1e-5
T = 3600.0
# The same states and covariances as the C++ builds, summed in another order: rounding only.
SAME_STATES_REL = 1e-9
# Every plan stops its search at scale_tolerance 1e-4 of |s| on the feasible side: its Pc is
# at most the target, and a point 2e-4 of |s| nearer 0 is still above it.
SCALE_TOLERANCE = 1e-4
ON_TARGET_REL = 1e-3  # as test_nc.py: the 1e-4 in s leaves Pc within 1e-3 below the target
SCAN_POINTS = 24  # per side of the fixed axis
MC_SAMPLES = 20000
MC_SIGMAS = 4.0  # |Monte Carlo mean - Pc| within 4 standard errors (fixed seed)
REFINED_REL = 1e-3  # the verification's own tolerance on Pc / max_pc (test_dynamics.py)


def load(path, max_pc=MAX_PC):
    conj = cavoid.read_conjunction(str(path))
    hbr = CARA_HBR_M if path == CARA else cavoid.resolve_hard_body_radius(conj).hbr_m
    return conj, hbr, cavoid.AvoidanceProblem(conj, hbr, cavoid.AvoidanceRequirement.pc_at_most(max_pc), 1)


def blockdiag(m):
    big = np.zeros((6, 6))
    big[:3, :3] = m
    big[3:, 3:] = m
    return big


def burn_covariance(dv, magnitude_fraction, pointing_rad):
    """C_dv in RTN at the burn, written out: (p|dv|)^2 along the burn, (d|dv|)^2 across it."""
    dv = np.asarray(dv, dtype=float)
    n = np.linalg.norm(dv)
    u = dv / n
    along = np.outer(u, u)
    return (magnitude_fraction * n) ** 2 * along + (pointing_rad * n) ** 2 * (np.eye(3) - along)


def impulse_map(problem, conj, t):
    """G = [M B(t); M D(t)] (6x3): the burn's inertial position / velocity change at TCA of object 1."""
    m = np.asarray(cavoid.rtn_to_inertial(conj.object1.r_m, conj.object1.v_mps))
    model = problem.model()
    return np.vstack([m @ np.asarray(model.position_from_impulse(t)), m @ np.asarray(model.velocity_from_impulse(t))])


def burnt_conjunction(path, problem, t, dv, extra_covariance=None):
    """The CDM's conjunction with object 1 moved by the burn, its inertial covariance kept
    (plus extra_covariance) and written back in the RTN frame of the moved state."""
    conj = cavoid.read_conjunction(str(path))
    o = conj.object1
    p_inertial = blockdiag(np.asarray(cavoid.rtn_to_inertial(o.r_m, o.v_mps)))
    p_inertial = p_inertial @ np.asarray(o.covariance_rtn) @ p_inertial.T
    if extra_covariance is not None:
        p_inertial = p_inertial + extra_covariance
    x = np.concatenate([o.r_m, o.v_mps]) + impulse_map(problem, conj, t) @ np.asarray(dv)
    o.r_m, o.v_mps = x[:3], x[3:]
    m1 = blockdiag(np.asarray(cavoid.rtn_to_inertial(o.r_m, o.v_mps)))
    o.covariance_rtn = m1.T @ p_inertial @ m1
    conj.object1 = o
    return conj


def nc2d_after(path, problem, hbr, t, dv, extra_covariance=None):
    r = cavoid.nc2d(burnt_conjunction(path, problem, t, dv, extra_covariance), hbr)
    assert r.converged
    return r.nc


def test_fixed_axis_burn_against_a_scan():
    conj, hbr, p = load(CARA)
    axis = np.asarray(cavoid.parse_thrust_axis("radial"))
    b = cavoid.plan_pc_method_constrained_burn(p, conj, "nc2d", T, cavoid.PcMethodConstraints(axis=axis))
    assert str(b.burn.status) == "uncertified", b.burn.message
    assert b.method == "nc2d" and b.pc_before > MAX_PC
    dv = np.asarray(b.burn.dv_rtn_mps)
    s = float(dv @ axis)
    assert np.linalg.norm(dv - s * axis) <= 1e-12 * abs(s)
    pc = nc2d_after(CARA, p, hbr, T, dv)
    assert pc == pytest.approx(b.pc_after, rel=SAME_STATES_REL)
    assert MAX_PC * (1 - ON_TARGET_REL) <= b.pc_after <= MAX_PC
    # No |s'| < |s| on either side meets the target (the scan, and just inside the tolerance).
    for side in (+1.0, -1.0):
        for f in list(np.linspace(0.0, 1.0, SCAN_POINTS, endpoint=False)[1:]) + [1 - 2 * SCALE_TOLERANCE]:
            assert nc2d_after(CARA, p, hbr, T, side * f * abs(s) * axis) > MAX_PC, (side, f)
    same = cavoid.plan_pc_method_axis_burn(p, conj, "nc2d", T, axis)
    assert np.array_equal(same.burn.dv_rtn_mps, b.burn.dv_rtn_mps)


def test_execution_error_plan_recomputed():
    conj, hbr, p = load(CARA)
    error = cavoid.ExecutionError(0.10, np.radians(3.0))
    b = cavoid.plan_pc_method_constrained_burn(p, conj, "nc2d", T, cavoid.PcMethodConstraints(error=error))
    assert str(b.burn.status) == "uncertified", b.burn.message
    dv = np.asarray(b.burn.dv_rtn_mps)
    g = impulse_map(p, conj, T)
    cov = g @ burn_covariance(dv, 0.10, np.radians(3.0)) @ g.T
    assert np.allclose(cavoid.burn_state_covariance_at_tca(p, conj, T, dv, error), cov, rtol=1e-12, atol=0.0)
    with_error = nc2d_after(CARA, p, hbr, T, dv, cov)
    assert with_error == pytest.approx(b.pc_after, rel=SAME_STATES_REL)
    pc, converged = cavoid.pc_after_burn_with_error(p, conj, "nc2d", T, dv, error)
    assert converged and pc == pytest.approx(b.pc_after, rel=1e-12)
    assert nc2d_after(CARA, p, hbr, T, dv) == pytest.approx(b.pc_after_without_error, rel=SAME_STATES_REL)
    assert MAX_PC * (1 - ON_TARGET_REL) <= b.pc_after <= MAX_PC
    # The first crossing along the ray: a burn 2e-4 shorter in the same direction is above the target.
    shorter = (1 - 2 * SCALE_TOLERANCE) * dv
    g_cov = g @ burn_covariance(shorter, 0.10, np.radians(3.0)) @ g.T
    assert nc2d_after(CARA, p, hbr, T, shorter, g_cov) > MAX_PC
    with pytest.raises(cavoid.InvalidArgument):
        cavoid.pc_after_burn_with_error(p, conj, "2d", T, dv, error)


def test_trigger_blackout_and_bad_input():
    conj, hbr, p = load(CARA)
    before = cavoid.nc2d(conj, hbr).nc
    c = cavoid.PcMethodConstraints()
    c.operations.blackouts = [cavoid.BlackoutWindow.hours(0.5, 2.0)]
    b = cavoid.plan_pc_method_constrained_burn(p, conj, "nc2d", T, c)
    assert str(b.burn.status) == "blackout"
    assert np.isnan(b.pc_before) and np.isnan(b.pc_after)
    c = cavoid.PcMethodConstraints()
    c.operations.trigger_pc = min(0.5, 2 * before)  # above this CDM's Nc2D: nothing to do
    b = cavoid.plan_pc_method_constrained_burn(p, conj, "nc2d", T, c)
    assert str(b.burn.status) == "not_needed"
    assert b.pc_before == pytest.approx(before, rel=1e-12)
    c.operations.trigger_pc = MAX_PC / 2  # the target above the trigger
    with pytest.raises(cavoid.InvalidArgument):
        cavoid.plan_pc_method_constrained_burn(p, conj, "nc2d", T, c)
    with pytest.raises(cavoid.InvalidArgument):
        cavoid.plan_pc_method_constrained_burn(p, conj, "2d", T, cavoid.PcMethodConstraints())
    with pytest.raises(cavoid.InvalidArgument):
        cavoid.plan_pc_method_constrained_burn(p, conj, "nc2d", T, cavoid.PcMethodConstraints(axis=[0.0, 0.0, 0.0]))
    with pytest.raises(cavoid.InvalidArgument):
        cavoid.plan_pc_method_axis_burn(p, conj, "nc9d", T, [0.0, 1.0, 0.0])


def several(max_pc):
    loaded = [load(path, max_pc) for path in (FIRST, SECOND)]
    conjs = [c for c, _, _ in loaded]
    hbrs = [h for _, h, _ in loaded]
    req = cavoid.AvoidanceRequirement.pc_at_most(max_pc)
    s = cavoid.several_conjunctions(conjs, hbrs, req, 1)
    return conjs, hbrs, s


@pytest.mark.parametrize("aggregate", [False, True])
def test_several_burn_recomputed(aggregate):
    max_pc = 1e-4
    t = 6 * 3600.0
    conjs, hbrs, s = several(max_pc)
    problems = s.problems
    planner = cavoid.MultiConjunctionPlanner(problems, s.tca_offsets_s)
    b = cavoid.plan_pc_method_several_burn(planner, conjs, ["nc2d", "nc2d"], t, aggregate)
    assert str(b.burn.status) == "uncertified", b.burn.message
    assert b.methods == ["nc2d", "nc2d"]
    dv = np.asarray(b.burn.dv_rtn_mps)
    free = np.asarray(planner.plan_at(t).dv_rtn_mps)  # the 2-D plan's direction, scaled
    assert np.linalg.norm(np.cross(dv, free)) <= 1e-12 * np.linalg.norm(dv) * np.linalg.norm(free)
    pcs = []
    for path, p, hbr, offset, outcome in zip((FIRST, SECOND), problems, hbrs, s.tca_offsets_s, b.burn.conjunctions):
        pcs.append(nc2d_after(path, p, hbr, t + offset, dv))
        assert pcs[-1] == pytest.approx(outcome.pc_after, rel=SAME_STATES_REL)
    f = 1 - np.prod(1 - np.asarray(pcs)) if aggregate else max(pcs)
    assert f == pytest.approx(b.pc_after, rel=SAME_STATES_REL)
    assert max_pc * (1 - ON_TARGET_REL) <= b.pc_after <= max_pc
    with pytest.raises(cavoid.InvalidArgument):
        cavoid.plan_pc_method_several_burn(planner, conjs, ["nc2d"], t)


@pytest.mark.parametrize("aggregate", [False, True])
def test_several_execution_error_by_monte_carlo(aggregate):
    max_pc = 1e-4
    t = 6 * 3600.0
    conjs, hbrs, s = several(max_pc)
    options = cavoid.AggregatePcOptions()
    options.aggregate = aggregate
    error = cavoid.ExecutionError(0.10, np.radians(3.0))
    planner = cavoid.SeveralExecutionErrorPlanner(conjs, hbrs, max_pc, 1, options, error)
    assert len(planner) == 2
    b = planner.plan_at(t)
    assert str(b.status) == "uncertified", b.message
    dv = np.asarray(b.dv_rtn_mps)
    cov = burn_covariance(dv, 0.10, np.radians(3.0))
    rng = np.random.default_rng(22)
    samples = rng.multivariate_normal(np.zeros(3), cov, size=MC_SAMPLES)
    expected = []
    for p, offset, outcome, without in zip(s.problems, s.tca_offsets_s, b.conjunctions, b.pc_after_without_error):
        a = np.asarray(p.miss_from_impulse(t + offset))
        m0 = np.asarray(p.miss_before_m())
        pcs = np.array([p.pc(m0 + a @ (dv + e)).pc for e in samples])
        mean, se = pcs.mean(), pcs.std() / np.sqrt(len(pcs))
        assert abs(mean - outcome.pc_after) <= MC_SIGMAS * se
        assert abs(mean - without) > MC_SIGMAS * se  # the Monte Carlo tells the error's effect apart
        assert cavoid.pc_with_execution_error(p, t + offset, dv, error).pc == pytest.approx(outcome.pc_after, rel=1e-12)
        assert p.pc(m0 + a @ dv).pc == pytest.approx(without, rel=1e-12)
        expected.append(outcome.pc_after)
    f = 1 - np.prod(1 - np.asarray(expected)) if aggregate else max(expected)
    assert f == pytest.approx(planner.requirement_pc(expected), rel=1e-12)
    assert max_pc * (1 - ON_TARGET_REL) <= f <= max_pc * (1 + 1e-9)
    assert planner.pc_after(t, dv) == pytest.approx(expected, rel=1e-12)


def test_several_verifier_with_error_and_aggregate():
    max_pc = 1e-4
    t = 6 * 3600.0
    conjs, hbrs, _ = several(max_pc)
    req = cavoid.AvoidanceRequirement.pc_at_most(max_pc)
    s = cavoid.several_conjunctions(conjs, hbrs, req, 1, cavoid.Dynamics.j2, t + 600.0)
    problems = s.problems
    plan = cavoid.MultiConjunctionPlanner(problems, s.tca_offsets_s).plan_at(t)
    verifier = cavoid.SeveralBurnVerifier(cavoid.Dynamics.j2, conjs, hbrs, req, 1, s, t + 600.0)
    exact = verifier.refine(t, plan.dv_rtn_mps)
    none = verifier.refine_with_execution_error(t, plan.dv_rtn_mps, cavoid.ExecutionError())
    assert exact.converged and none.converged, (exact.message, none.message)
    assert np.array_equal(none.dv_rtn_mps, exact.dv_rtn_mps)
    agg = verifier.refine_aggregate(t, plan.dv_rtn_mps, max_pc)
    assert agg.converged, agg.message
    total = 1 - np.prod([1 - e.pc for e in agg.encounters])
    assert abs(total / max_pc - 1) <= REFINED_REL
    error = cavoid.ExecutionError(0.10, np.radians(3.0))
    with_error = verifier.refine_with_execution_error(t, plan.dv_rtn_mps, error)
    assert with_error.converged, with_error.message
    assert abs(max(e.pc for e in with_error.encounters) / max_pc - 1) <= REFINED_REL
    # The same direction; the burn's covariance makes the refined burn differ from the exact one.
    dv, dv0 = np.asarray(with_error.dv_rtn_mps), np.asarray(exact.dv_rtn_mps)
    assert np.linalg.norm(np.cross(dv, dv0)) <= 1e-9 * np.linalg.norm(dv) * np.linalg.norm(dv0)
    assert abs(np.linalg.norm(dv) / np.linalg.norm(dv0) - 1) > REFINED_REL
    both = verifier.refine_aggregate_with_execution_error(t, plan.dv_rtn_mps, max_pc, error)
    assert both.converged, both.message
    assert abs((1 - np.prod([1 - e.pc for e in both.encounters])) / max_pc - 1) <= REFINED_REL


def test_several_constrained_axis_burn_against_a_scan():
    """plan_pc_method_several_constrained_burn with an in-track axis and --aggregate-pc: the burn
    is along the axis, the aggregate of the Nc2D_i recomputed here meets the target, and no
    smaller |s| on either side does (a scan of the recomputed aggregate)."""
    max_pc = 1e-4
    t = 6 * 3600.0
    conjs, hbrs, s = several(max_pc)
    planner = cavoid.MultiConjunctionPlanner(s.problems, s.tca_offsets_s)
    axis = np.asarray(cavoid.parse_thrust_axis("intrack"))
    c = cavoid.PcMethodSeveralConstraints(axis=axis)
    b = cavoid.plan_pc_method_several_constrained_burn(planner, conjs, ["nc2d", "nc2d"], t, True, c)
    assert str(b.burn.status) == "uncertified", b.burn.message
    assert list(b.pc_after_without_error) == []
    dv = np.asarray(b.burn.dv_rtn_mps)
    sign_s = float(dv @ axis)
    assert np.linalg.norm(dv - sign_s * axis) <= 1e-12 * abs(sign_s)

    def aggregate(dv_try):
        pcs = [
            nc2d_after(path, p, hbr, t + offset, dv_try)
            for path, p, hbr, offset in zip((FIRST, SECOND), s.problems, hbrs, s.tca_offsets_s)
        ]
        return 1 - np.prod(1 - np.asarray(pcs))

    assert aggregate(dv) == pytest.approx(b.pc_after, rel=SAME_STATES_REL)
    assert max_pc * (1 - ON_TARGET_REL) <= b.pc_after <= max_pc
    for side in (+1.0, -1.0):
        for f in list(np.linspace(0.0, 1.0, SCAN_POINTS, endpoint=False)[1:]) + [1 - 2 * SCALE_TOLERANCE]:
            assert aggregate(side * f * abs(sign_s) * axis) > max_pc, (side, f)
    # A trigger above the aggregate before the burn: nothing to do; a blackout: not evaluated.
    c.operations.trigger_pc = min(0.5, 2 * b.pc_before)
    assert str(cavoid.plan_pc_method_several_constrained_burn(planner, conjs, ["nc2d"] * 2, t, True, c).burn.status) == (
        "not_needed"
    )
    c = cavoid.PcMethodSeveralConstraints()
    c.operations.blackouts = [cavoid.BlackoutWindow.hours(5.0, 7.0)]
    assert str(cavoid.plan_pc_method_several_constrained_burn(planner, conjs, ["nc2d"] * 2, t, False, c).burn.status) == (
        "blackout"
    )
    with pytest.raises(cavoid.InvalidArgument):
        error = cavoid.PcMethodSeveralConstraints(error=cavoid.ExecutionError(0.05, 0.0))
        cavoid.plan_pc_method_several_constrained_burn(planner, conjs, ["2d", "nc2d"], t, False, error)


def test_return_after_a_fixed_axis_burn_reaches_the_reference():
    """plan_pc_return_after_burn after a radial fixed-axis burn (38771, 2-D Pc 1.56e-3 to 1e-4,
    6 h before TCA): replayed with the NumPy CW
    closed forms from the burn to the end of the return, the state relative to the reference is
    zero to 1e-9 of the drift scale."""
    from conftest import np_phi_rr, np_phi_rv, np_phi_vr, np_phi_vv

    conj, hbr, p = load(FIRST, 1e-4)
    t = 6 * 3600.0
    burn = cavoid.FixedAxisPlanner(p, np.asarray(cavoid.parse_thrust_axis("radial"))).plan_at(t)
    assert str(burn.status) == "ok", burn.message
    window = cavoid.ReturnWindow.after_within(1800.0, 12 * 3600.0)
    plan = cavoid.plan_pc_return_after_burn(p, burn, window)
    assert str(plan.status) == "ok", plan.message
    assert np.array_equal(plan.burn.dv_rtn_mps, burn.dv_rtn_mps)
    n = p.reference_orbit().mean_motion_radps()

    def cw(x, dt):
        r, v = x[:3], x[3:]
        return np.concatenate(
            [np_phi_rr(n, dt) @ r + np_phi_rv(n, dt) @ v, np_phi_vr(n, dt) @ r + np_phi_vv(n, dt) @ v]
        )

    ret = plan.return_optimum.manoeuvre
    x = cw(np.concatenate([np.zeros(3), np.asarray(burn.dv_rtn_mps)]), t)  # at TCA
    x = cw(x, ret.t_1_after_tca_s)
    x[3:] += ret.dv_1_mps
    x = cw(x, ret.t_2_after_tca_s - ret.t_1_after_tca_s)
    x[3:] += ret.dv_2_mps
    assert np.linalg.norm(x[:3]) + np.linalg.norm(x[3:]) / n <= 1e-9 * ret.drift_scale_m
    assert plan.dv_total_mps == pytest.approx(
        burn.dv_norm_mps + np.linalg.norm(ret.dv_1_mps) + np.linalg.norm(ret.dv_2_mps), rel=1e-12
    )
