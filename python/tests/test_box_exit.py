"""Box exit: the closed form against a NumPy re-implementation (min p_i/|a_i|), the
vectorised call against the scalar one, the impulse against its definition, the window
optimum against a dense NumPy grid, and against the NLopt planner (independent method)."""

import numpy as np
import pytest

import cavoid
from conftest import np_box_exit_min_dv, np_phi_rv

# Both sides compute p/|a| from the same Phi_rv up to the 1-cos form: a few ulps.
REL_CLOSED = 1e-12
# NLopt's certificate: constraint_tolerance 1e-9 relative and a KKT check at 1e-6; the
# planner's own tests accept 1e-7 relative to the closed form.
REL_NLOPT = 1e-7


@pytest.fixture(params=["leo", "geo"])
def regime(request):
    return cavoid.find_regime(request.param)


def test_scalar_against_numpy(regime):
    orbit, box = regime.orbit(), regime.box
    n = orbit.mean_motion_radps()
    for t in np.geomspace(180.0, 72 * 3600.0, 40):
        m = cavoid.box_exit_min_dv(orbit, float(t), box)
        dv, axis = np_box_exit_min_dv(n, t, box.half_size_m)
        assert m.dv_norm_mps == pytest.approx(dv, rel=REL_CLOSED)
        assert int(m.exit_axis) == axis
        # The impulse reaches its face exactly and has the reported norm.
        r = np_phi_rv(n, t) @ m.dv_mps
        assert r[axis] == pytest.approx(box.half_size_m[axis], rel=REL_CLOSED)
        assert np.linalg.norm(m.dv_mps) == pytest.approx(m.dv_norm_mps, rel=REL_CLOSED)


def test_vectorised_equals_scalar(leo):
    orbit, box = leo.orbit(), leo.box
    t = np.linspace(180.0, 72 * 3600.0, 1001)
    a = cavoid.box_exit_min_dv(orbit, t, box)
    assert len(a) == 1001 and a.dv_mps.shape == (1001, 3)
    for k in range(0, 1001, 50):
        m = cavoid.box_exit_min_dv(orbit, float(t[k]), box)
        assert a.dv_norm_mps[k] == m.dv_norm_mps
        assert np.array_equal(a.dv_mps[k], m.dv_mps)
        assert a.exit_axis[k] == int(m.exit_axis)
        assert a.ddv_dt_mps_per_s[k] == m.ddv_dt_mps_per_s
    np.testing.assert_array_equal(a.t_before_tca_s, t)
    # Shapes carry over: a (2, 3) grid of times gives (2, 3) and (2, 3, 3).
    g = cavoid.box_exit_min_dv(orbit, t[:6].reshape(2, 3), box)
    assert g.dv_norm_mps.shape == (2, 3) and g.dv_mps.shape == (2, 3, 3)


def test_vectorised_against_numpy_closed_form(leo):
    orbit, box = leo.orbit(), leo.box
    n = orbit.mean_motion_radps()
    t = np.linspace(180.0, 72 * 3600.0, 5000)
    s, c = np.sin(n * t), np.cos(n * t)
    rows = np.stack([np.hypot(s, 2 * (1 - c)), np.hypot(-2 * (1 - c), 4 * s - 3 * n * t), np.abs(s)], axis=1) / n
    cost = np.asarray(box.half_size_m) / rows
    a = cavoid.box_exit_min_dv(orbit, t, box)
    np.testing.assert_allclose(a.dv_norm_mps, cost.min(axis=1), rtol=REL_CLOSED)
    np.testing.assert_array_equal(a.exit_axis, cost.argmin(axis=1))


def test_ddv_dt_is_the_derivative(leo):
    orbit, box = leo.orbit(), leo.box
    t, h = 3600.0, 1e-3
    m = cavoid.box_exit_min_dv(orbit, t, box)
    fd = (cavoid.box_exit_min_dv(orbit, t + h, box).dv_norm_mps - cavoid.box_exit_min_dv(orbit, t - h, box).dv_norm_mps) / (2 * h)
    # Central difference: truncation h^2 |f'''| and rounding eps |f| / h, both < 1e-12 m/s/s here.
    assert m.ddv_dt_mps_per_s == pytest.approx(fd, rel=1e-5, abs=1e-12)


def test_vectorised_errors(leo):
    orbit, box = leo.orbit(), leo.box
    with pytest.raises(cavoid.InvalidArgument, match="t_before_tca_s = -5"):
        cavoid.box_exit_min_dv(orbit, np.array([100.0, -5.0, 200.0]), box)
    with pytest.raises(cavoid.InvalidArgument, match="not smaller than the orbit radius"):
        cavoid.box_exit_min_dv(orbit, np.array([100.0]), cavoid.ProximityBox([8e6, 1.0, 1.0]))
    with pytest.raises(cavoid.InvalidArgument, match="phase"):
        cavoid.box_exit_min_dv(orbit, 1e15, box)
    with pytest.raises(cavoid.InvalidArgument, match="speed of light"):
        cavoid.box_exit_min_dv(orbit, 1e-12, box)


def test_window_optimum_against_numpy_grid(leo):
    orbit, box = leo.orbit(), leo.box
    window = cavoid.BurnWindow(3600.0, 6 * 3600.0)
    best = cavoid.box_exit_window_optimum(orbit, window, box)
    t = np.linspace(window.t_min_before_tca_s, window.t_max_before_tca_s, 200001)
    grid = cavoid.box_exit_min_dv(orbit, t, box).dv_norm_mps
    # The exact optimum is below every grid point, and the grid's best is within the
    # quadratic error of its 0.1 s spacing of it.
    assert best.manoeuvre.dv_norm_mps <= grid.min() * (1 + 1e-15)
    assert best.manoeuvre.dv_norm_mps == pytest.approx(grid.min(), rel=1e-9)
    assert window.contains(best.t_before_tca_s)


def test_against_nlopt(leo, geo):
    for regime in (leo, geo):
        orbit, box = regime.orbit(), regime.box
        crit = cavoid.BoxExitCriterion(box)
        for t in (600.0, 3600.0, 20000.0):
            exact = cavoid.box_exit_min_dv(orbit, t, box)
            r = cavoid.solve_nlopt(orbit, crit, cavoid.ImpulsiveProblem(cavoid.BurnWindow.at(t)))
            assert r.status == cavoid.SolveStatus.ok
            assert r.dv_norm_mps == pytest.approx(exact.dv_norm_mps, rel=REL_NLOPT)
        w = cavoid.BurnWindow(3000.0, 4000.0)
        r = cavoid.solve_nlopt(orbit, crit, cavoid.ImpulsiveProblem(w))
        best = cavoid.box_exit_window_optimum(orbit, w, box)
        assert r.status == cavoid.SolveStatus.ok
        assert r.dv_norm_mps == pytest.approx(best.manoeuvre.dv_norm_mps, rel=REL_NLOPT)


def test_intrack_theory(leo):
    n = leo.orbit().mean_motion_radps()
    t = np.array([600.0, 3600.0])
    got = cavoid.intrack_theory_dv_mps(n, t, 1000.0)
    np.testing.assert_allclose(got, 1000.0 / np.abs(4 * np.sin(n * t) / n - 3 * t), rtol=1e-13)
    assert np.isinf(cavoid.intrack_theory_dv_mps(n, 0.0, 1000.0))
