"""Python subclasses of TcaCriterion and LinearTransitionModel solved by the C++ NLopt
planner through the trampolines, checked against closed forms."""

import numpy as np
import pytest

import cavoid
from conftest import np_phi_rv, np_phi_vv

# See test_box_exit.REL_NLOPT.
REL_NLOPT = 1e-7


class Sphere(cavoid.TcaCriterion):
    """Outside a sphere of radius R [m] at TCA: one smooth, non-affine branch."""

    def __init__(self, radius_m):
        super().__init__()
        self.radius_m = radius_m
        self.calls = 0

    def name(self):
        return "sphere"

    def branch_count(self):
        return 1

    def branch_label(self, branch):
        return "outside"

    def branch_constraint(self, branch, r):
        self.calls += 1
        norm = np.linalg.norm(r)
        grad = -r / (norm * self.radius_m) if norm > 0 else np.zeros(3)
        return 1.0 - norm / self.radius_m, grad


class PyBox(cavoid.TcaCriterion):
    """The memo's box exit written again in Python, with its mirror and affine hints."""

    def __init__(self, half):
        super().__init__()
        self.half = np.asarray(half, dtype=float)

    def name(self):
        return "pybox"

    def branch_count(self):
        return 6

    def branch_label(self, branch):
        return ("+" if branch % 2 == 0 else "-") + "xyz"[branch // 2]

    def branch_constraint(self, branch, r):
        axis, sign = branch // 2, (1.0 if branch % 2 == 0 else -1.0)
        grad = np.zeros(3)
        grad[axis] = -sign / self.half[axis]
        return 1.0 - sign * r[axis] / self.half[axis], grad

    def branch_is_affine(self, branch):
        return True

    def mirror_of(self, branch):
        return branch - 1 if branch % 2 else None


def test_sphere_against_svd(leo):
    """Minimum |dv| with |Phi_rv dv| = R is R / sigma_max(Phi_rv)."""
    orbit = leo.orbit()
    n = orbit.mean_motion_radps()
    crit = Sphere(1000.0)
    for t in (900.0, 3600.0, 10000.0):
        r = cavoid.solve_nlopt(orbit, crit, cavoid.ImpulsiveProblem(cavoid.BurnWindow.at(t)))
        assert r.status == cavoid.SolveStatus.ok, r.message
        sigma = np.linalg.svd(np_phi_rv(n, t), compute_uv=False)[0]
        assert r.dv_norm_mps == pytest.approx(1000.0 / sigma, rel=REL_NLOPT)
        assert np.linalg.norm(np_phi_rv(n, t) @ r.dv_mps) == pytest.approx(1000.0, rel=1e-8)
    assert crit.calls > 0


def test_python_box_equals_cpp_box(leo):
    orbit, box = leo.orbit(), leo.box
    problem = cavoid.ImpulsiveProblem(cavoid.BurnWindow(3000.0, 4000.0))
    cpp = cavoid.solve_nlopt(orbit, cavoid.BoxExitCriterion(box), problem)
    py = cavoid.solve_nlopt(orbit, PyBox(box.half_size_m), problem)
    assert py.status == cavoid.SolveStatus.ok
    assert py.dv_norm_mps == pytest.approx(cpp.dv_norm_mps, rel=1e-12)
    assert py.t_before_tca_s == pytest.approx(cpp.t_before_tca_s, rel=1e-9)
    # Same criterion through the C++ base methods (virtual dispatch into Python).
    assert cavoid.TcaCriterion.branch_count(PyBox(box.half_size_m)) == 6
    assert PyBox(box.half_size_m).is_satisfied(np.array([0.0, 1001.0, 0.0]), 0.0)
    assert not PyBox(box.half_size_m).is_satisfied(np.array([0.0, 999.0, 0.0]), 0.0)


def test_python_unreachable_is_proven(leo):
    """Affine Python branches let the planner prove unreachability before any solve."""
    r = cavoid.solve_nlopt(leo.orbit(), PyBox([1e5, 1e5, 1e5]),
                           cavoid.ImpulsiveProblem(cavoid.BurnWindow.at(600.0), 1e-3))
    assert r.status == cavoid.SolveStatus.failed
    assert r.proven_unreachable()


class PyCw(cavoid.LinearTransitionModel):
    def __init__(self, n):
        super().__init__()
        self.n = n

    def name(self):
        return "pycw"

    def position_from_impulse(self, t):
        return np_phi_rv(self.n, t)

    def position_from_impulse_rate(self, t):
        return np_phi_vv(self.n, t)

    def velocity_from_impulse(self, t):
        omega = np.array([[0.0, -self.n, 0.0], [self.n, 0.0, 0.0], [0.0, 0.0, 0.0]])
        return np_phi_vv(self.n, t) + omega @ np_phi_rv(self.n, t)

    def time_scale_s(self):
        return 1.0 / self.n


def test_python_model(leo):
    orbit, box = leo.orbit(), leo.box
    problem = cavoid.ImpulsiveProblem(cavoid.BurnWindow(3000.0, 4000.0))
    r = cavoid.solve_nlopt(PyCw(orbit.mean_motion_radps()), cavoid.BoxExitCriterion(box), problem)
    best = cavoid.box_exit_window_optimum(orbit, problem.window, box)
    assert r.status == cavoid.SolveStatus.ok
    assert r.dv_norm_mps == pytest.approx(best.manoeuvre.dv_norm_mps, rel=REL_NLOPT)


def test_exception_in_override_is_reraised(leo):
    class Boom(Sphere):
        def branch_constraint(self, branch, r):
            raise RuntimeError("boom from Python")

    with pytest.raises(RuntimeError, match="boom from Python"):
        cavoid.solve_nlopt(leo.orbit(), Boom(1000.0), cavoid.ImpulsiveProblem(cavoid.BurnWindow.at(3600.0)))


def test_wrong_return_type(leo):
    class Wrong(Sphere):
        def branch_constraint(self, branch, r):
            return "not a number"

    with pytest.raises(TypeError, match="branch_constraint must return a tuple"):
        cavoid.solve_nlopt(leo.orbit(), Wrong(1000.0), cavoid.ImpulsiveProblem(cavoid.BurnWindow.at(3600.0)))


def test_missing_override_and_missing_init(leo):
    class Empty(cavoid.TcaCriterion):
        pass

    problem = cavoid.ImpulsiveProblem(cavoid.BurnWindow.at(3600.0))
    with pytest.raises(TypeError, match="must override branch_count"):
        cavoid.solve_nlopt(leo.orbit(), Empty(), problem)

    class NoInit(Sphere):
        def __init__(self):
            pass

    with pytest.raises(TypeError, match="__init__"):
        cavoid.solve_nlopt(leo.orbit(), NoInit(), problem)


def test_criterion_usable_again_after_error(leo):
    """The recorded error is cleared: the same object solves normally afterwards."""

    class Flaky(Sphere):
        fail = True

        def branch_constraint(self, branch, r):
            if self.fail:
                raise KeyError("once")
            return super().branch_constraint(branch, r)

    crit = Flaky(1000.0)
    problem = cavoid.ImpulsiveProblem(cavoid.BurnWindow.at(3600.0))
    with pytest.raises(KeyError):
        cavoid.solve_nlopt(leo.orbit(), crit, problem)
    crit.fail = False
    assert cavoid.solve_nlopt(leo.orbit(), crit, problem).status == cavoid.SolveStatus.ok


def test_exception_inside_nlopt_is_reraised(leo):
    """An override that raises only after some calls raises inside NLopt's callbacks, which
    turn every exception into a forced stop: the binding must still re-raise the original."""

    class Late(Sphere):
        def branch_constraint(self, branch, r):
            if self.calls >= 3:
                raise ZeroDivisionError("late failure")
            return super().branch_constraint(branch, r)

    with pytest.raises(ZeroDivisionError, match="late failure"):
        cavoid.solve_nlopt(leo.orbit(), Late(1000.0), cavoid.ImpulsiveProblem(cavoid.BurnWindow.at(3600.0)))
