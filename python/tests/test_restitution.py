"""Restitution from Python: the closed-form return brings the CW state to zero, and the
joint optimum never costs more in total than the minimum-dv exit plus its own return."""

import numpy as np
import pytest

import cavoid

ZERO_STATE_REL = 1e-9  # of the drift scale, as the C++ tests


def leo():
    return cavoid.memo_orbit_from_altitude(800e3)


def cw_propagate(n, state, t):
    """Independent CW propagation (Clohessy-Wiltshire closed form, memo's x radial, y in-track)."""
    x, y, z, vx, vy, vz = state
    s, c = np.sin(n * t), np.cos(n * t)
    rr = np.array([[4 - 3 * c, 0, 0], [6 * (s - n * t), 1, 0], [0, 0, c]])
    rv = np.array([[s / n, 2 * (1 - c) / n, 0], [2 * (c - 1) / n, (4 * s - 3 * n * t) / n, 0], [0, 0, s / n]])
    vr = np.array([[3 * n * s, 0, 0], [6 * n * (c - 1), 0, 0], [0, 0, -n * s]])
    vv = np.array([[c, 2 * s, 0], [-2 * s, 4 * c - 3, 0], [0, 0, c]])
    r, v = np.array([x, y, z]), np.array([vx, vy, vz])
    return np.concatenate([rr @ r + rv @ v, vr @ r + vv @ v])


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
