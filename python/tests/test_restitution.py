"""Restitution from Python: the closed-form return brings the CW state to zero, the joint
optimum never costs more in total than the minimum-dv burn plus its own return (box and Pc
criteria), and the joint Pc burn still meets the threshold."""

import numpy as np
import pytest

import cavoid
from conftest import np_phi_rr, np_phi_rv, np_phi_vr, np_phi_vv

ZERO_STATE_REL = 1e-9  # of the drift scale, as the C++ tests


def leo():
    return cavoid.memo_orbit_from_altitude(800e3)


def cw_propagate(n, state, t):
    """CW propagation by the NumPy closed forms of conftest (independent of the C++)."""
    r, v = state[:3], state[3:]
    return np.concatenate([np_phi_rr(n, t) @ r + np_phi_rv(n, t) @ v, np_phi_vr(n, t) @ r + np_phi_vv(n, t) @ v])


def test_cw_return_reaches_zero():
    orbit = leo()
    n = orbit.mean_motion_radps()
    state = cavoid.cw_state_at_tca_after_impulse(n, np.array([0.0, 0.01, 0.002]), 6 * 3600.0)
    ret = cavoid.cw_return(orbit, state, 600.0, 600.0 + 0.4 * orbit.period_s())
    x = cw_propagate(n, state, ret.t_1_after_tca_s)
    x[3:] += ret.dv_1_mps
    x = cw_propagate(n, x, ret.t_2_after_tca_s - ret.t_1_after_tca_s)
    x[3:] += ret.dv_2_mps
    scale = ret.drift_scale_m
    assert np.linalg.norm(x[:3]) + np.linalg.norm(x[3:]) / n <= ZERO_STATE_REL * scale


def test_joint_optimum_never_dearer():
    orbit = leo()
    box = cavoid.find_regime("leo").box
    window = cavoid.ReturnWindow.after_within(3600.0, 6 * 3600.0)
    for hours in (1.0, 6.0, 24.0):
        avoid = cavoid.plan_avoidance_then_return(orbit, box, hours * 3600.0, window)
        joint = cavoid.plan_minimum_total(orbit, box, hours * 3600.0, window)
        assert avoid.status == cavoid.SolveStatus.ok
        assert joint.dv_total_mps <= avoid.dv_total_mps * (1 + 1e-12)
        assert joint.dv_avoid_norm_mps >= avoid.dv_avoid_norm_mps * (1 - 1e-9)


def test_bad_windows_are_invalid_argument():
    with pytest.raises(cavoid.InvalidArgument):
        cavoid.ReturnWindow(-1.0, 10.0)
    with pytest.raises(cavoid.InvalidArgument):
        cavoid.ReturnWindow(10.0, 10.0)


def test_pc_joint_optimum_meets_threshold_and_is_never_dearer():
    import pathlib

    root = pathlib.Path(__file__).resolve().parents[2]
    xml = root / "data" / "cdm" / "fixtures" / "xml" / "000038771_conj_000030802_20201216_182131_20201215_171306.xml"
    conj = cavoid.conjunction_from_cdm(cavoid.read_cdm_file(str(xml)))
    hbr = cavoid.resolve_hard_body_radius(conj).hbr_m
    problem = cavoid.AvoidanceProblem(conj, hbr, cavoid.AvoidanceRequirement.pc_at_most(1e-4), 1)
    planner = cavoid.ExactAvoidancePlanner(problem)
    window = cavoid.ReturnWindow.after_within(1800.0, 12 * 3600.0)
    avoid = cavoid.plan_pc_avoidance_then_return(planner, 24 * 3600.0, window)
    joint = cavoid.plan_pc_minimum_total(planner, 24 * 3600.0, window)
    assert avoid.status == cavoid.SolveStatus.ok
    assert joint.status == cavoid.SolveStatus.ok
    assert joint.dv_total_mps <= avoid.dv_total_mps * (1 + 1e-12)
    # The joint burn, checked independently: Pc at the miss it produces.
    a = problem.miss_from_impulse(24 * 3600.0)
    miss = problem.miss_before_m() + a @ joint.burn.dv_rtn_mps
    assert problem.pc(miss).pc <= 1e-4 * (1 + 1e-9)
