"""The package mirrors the C++ areas, enums print their CSV spelling, the old names are
aliases, and a Python LinearTransitionModel plugs into the exact planner."""

import pathlib

import numpy as np
import pytest

import cavoid

DATA = pathlib.Path(__file__).resolve().parents[2] / "data" / "cdm"
CDM = DATA / "cara-pc" / "000038771_conj_000030802_20201216_182131_20201215_171306.cdm"

# A Python model evaluates the same CW matrices as the C++ one: the burns agree to rounding.
SAME_MODEL_REL = 1e-12


def test_submodules_hold_the_areas_objects():
    assert cavoid.avoidance.ExactAvoidancePlanner is cavoid.ExactAvoidancePlanner
    assert cavoid.conjunction.pc_2d is cavoid.pc_2d
    assert cavoid.impulsive.box_exit_min_dv is cavoid.box_exit_min_dv
    assert cavoid.electrostatic.plan_three_phase is cavoid.plan_three_phase
    for module in (cavoid.avoidance, cavoid.conjunction, cavoid.impulsive, cavoid.electrostatic):
        for name in module.__all__:
            assert getattr(module, name) is getattr(cavoid, name), name


def test_enums_print_their_csv_spelling_and_old_names_are_aliases():
    assert str(cavoid.PlanStatus.not_needed) == "not_needed"
    assert str(cavoid.PlanStatus.uncertified) == "uncertified"
    assert str(cavoid.Axis.intrack) == "intrack"
    assert str(cavoid.ScheduleBranch.apoapsis) == "apoapsis"
    assert cavoid.SolveStatus is cavoid.PlanStatus and cavoid.AvoidanceStatus is cavoid.PlanStatus
    assert cavoid.optimize_mu_I is cavoid.optimise_mu_I
    for gone in ("status_name", "avoidance_status_name", "axis_name", "branch_name", "phase_method_name"):
        assert not hasattr(cavoid, gone)


class PythonCw(cavoid.LinearTransitionModel):
    """CW of a circular orbit, written in Python (the trampoline)."""

    def __init__(self, orbit):
        super().__init__()
        self.n = orbit.mean_motion_radps()

    def name(self):
        return "python_cw"

    def position_from_impulse(self, t):
        return cavoid.cw_phi_rv(self.n, t)

    def position_from_impulse_rate(self, t):
        return cavoid.cw_phi_vv(self.n, t)

    def velocity_from_impulse(self, t):
        omega = np.array([[0.0, -self.n, 0.0], [self.n, 0.0, 0.0], [0.0, 0.0, 0.0]])
        return cavoid.cw_phi_vv(self.n, t) + omega @ cavoid.cw_phi_rv(self.n, t)

    def time_scale_s(self):
        return 1.0 / self.n


def test_a_python_model_plugs_into_the_exact_planner():
    conj = cavoid.read_conjunction(str(CDM))
    req = cavoid.AvoidanceRequirement.pc_at_most(1e-4)
    default = cavoid.AvoidanceProblem(conj, 10.0, req, 1)
    user = cavoid.AvoidanceProblem(conj, 10.0, req, 1, PythonCw(default.reference_orbit()))
    assert user.model().name() == "python_cw"
    for t in (3600.0, 6 * 3600.0):
        b = cavoid.ExactAvoidancePlanner(user).plan_at(t)
        b_default = cavoid.ExactAvoidancePlanner(default).plan_at(t)
        assert str(b.status) == "ok"
        assert b.dv_norm_mps == pytest.approx(b_default.dv_norm_mps, rel=SAME_MODEL_REL)
