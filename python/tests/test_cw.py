"""CW matrices against NumPy re-implementations of memo Eq. (1), scalar and vectorised."""

import numpy as np
import pytest

import cavoid
from conftest import np_phi_rr, np_phi_rv, np_phi_vr, np_phi_vv

# The C++ evaluates 1 - cos as 2 sin^2(theta/2) and the NumPy form directly: at the phases
# used here (n t up to ~30 rad) they agree to a few ulps of the largest entry.
REL = 1e-12
N_LEO = cavoid.find_regime("leo").orbit().mean_motion_radps()
TIMES = np.array([1.0, 60.0, 1000.0, 3600.0, 5000.0, 86400.0 * 3])


@pytest.mark.parametrize(
    "cpp, ref",
    [(cavoid.cw_phi_rv, np_phi_rv), (cavoid.cw_phi_vv, np_phi_vv), (cavoid.cw_phi_rr, np_phi_rr),
     (cavoid.cw_phi_vr, np_phi_vr)],
)
def test_blocks_against_numpy(cpp, ref):
    for t in TIMES:
        got, want = cpp(N_LEO, float(t)), ref(N_LEO, t)
        assert got.shape == (3, 3)
        np.testing.assert_allclose(got, want, rtol=REL, atol=REL * np.abs(want).max())


def test_vectorised_equals_scalar_exactly():
    t = np.linspace(-7200.0, 7200.0, 101).reshape(1, 101)
    many = cavoid.cw_phi_rv(N_LEO, t)
    assert many.shape == (1, 101, 3, 3)
    for k in range(101):
        assert np.array_equal(many[0, k], cavoid.cw_phi_rv(N_LEO, float(t[0, k])))
    assert cavoid.cw_stm(N_LEO, [1.0, 2.0]).shape == (2, 6, 6)
    assert cavoid.cw_stm(N_LEO, 3).shape == (6, 6)  # an int goes the array way, still one matrix


def test_stm_group_property():
    a, b = 1234.5, 2345.25
    lhs = cavoid.cw_stm(N_LEO, a + b)
    rhs = cavoid.cw_stm(N_LEO, a) @ cavoid.cw_stm(N_LEO, b)
    np.testing.assert_allclose(lhs, rhs, rtol=1e-10, atol=1e-10 * np.abs(lhs).max())
    np.testing.assert_allclose(cavoid.cw_stm(N_LEO, -a) @ cavoid.cw_stm(N_LEO, a), np.eye(6), atol=1e-9)


def test_propagate_matches_derivative():
    """Central difference of cw_propagate in time against cw_derivative (the equations of motion)."""
    x0 = np.array([100.0, -200.0, 50.0, 0.1, -0.05, 0.02])
    t, h = 1000.0, 1e-2
    x = cavoid.cw_propagate(x0, N_LEO, t)
    fd = (cavoid.cw_propagate(x0, N_LEO, t + h) - cavoid.cw_propagate(x0, N_LEO, t - h)) / (2 * h)
    # O(h^2 |x'''|) truncation plus rounding of |x| eps / h: about 1e-9 here.
    np.testing.assert_allclose(fd, cavoid.cw_derivative(x, N_LEO), rtol=1e-6, atol=1e-8)
    xs = cavoid.cw_propagate(x0, N_LEO, np.array([0.0, t]))
    assert xs.shape == (2, 6)
    np.testing.assert_array_equal(xs[1], x)
    np.testing.assert_allclose(xs[0], x0, rtol=0, atol=0)


def test_models(leo):
    model = cavoid.CwTransitionModel(leo.orbit())
    assert model.name() == "cw"
    np.testing.assert_array_equal(model.position_from_impulse(3600.0), cavoid.cw_phi_rv(N_LEO, 3600.0))
    assert model.time_scale_s() == pytest.approx(1.0 / N_LEO, rel=1e-15)
