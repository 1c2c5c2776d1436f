"""The algorithms written once over every planner's Burn: the NLopt cross-check and the return
after a burn, on the box exit and a real conjunction's Pc burn, each against an independent
method (NLopt against the closed form; a replay of the return with a CW transition matrix
written out in NumPy)."""

import pathlib

import numpy as np
import pytest

import cavoid

CDM = (
    pathlib.Path(__file__).resolve().parents[2]
    / "data"
    / "cdm"
    / "cara-pc"
    / "000038771_conj_000030802_20201216_182131_20201215_171306.cdm"
)
# NLopt (xtol_rel 1e-12) and the exact planners find the same minimum far better than this.
NLOPT_AGREES_REL = 1e-6
# The replayed state after the return is zero to this fraction of the drift it removes.
REPLAY_ARRIVAL_REL = 1e-9


def closed_form_burn(orbit, box, t):
    m = cavoid.box_exit_min_dv(orbit, t, box)
    return cavoid.Burn(cavoid.PlanStatus.ok, t, m.dv_mps, "closed form")


def cw_stm(n, t):
    """The Clohessy-Wiltshire state transition matrix (x radial, y in-track, z cross-track),
    written out here from the closed-form solution, independently of cavoid's."""
    s, c, nt = np.sin(n * t), np.cos(n * t), n * t
    return np.array(
        [
            [4 - 3 * c, 0, 0, s / n, 2 * (1 - c) / n, 0],
            [6 * (s - nt), 1, 0, -2 * (1 - c) / n, (4 * s - 3 * nt) / n, 0],
            [0, 0, c, 0, 0, s / n],
            [3 * n * s, 0, 0, c, 2 * s, 0],
            [-6 * n * (1 - c), 0, 0, -2 * s, 4 * c - 3, 0],
            [0, 0, -n * s, 0, 0, c],
        ]
    )


def replay(n, t_before, dv, ret):
    """CW states at TCA and after the two return burns, by the NumPy STM above."""
    at_tca = cw_stm(n, t_before) @ np.concatenate([np.zeros(3), dv])
    x = cw_stm(n, ret.t_1_after_tca_s) @ at_tca
    x[3:] += ret.dv_1_mps
    x = cw_stm(n, ret.t_2_after_tca_s - ret.t_1_after_tca_s) @ x
    x[3:] += ret.dv_2_mps
    return at_tca, x


def test_burn_holds_the_common_fields_and_the_plans_derive_from_it():
    b = cavoid.Burn(cavoid.PlanStatus.ok, 3600.0, np.array([0.0, 0.3, 0.4]))
    assert b.dv_norm_mps == pytest.approx(0.5, rel=1e-15)
    assert b.usable() and b.message == ""
    assert issubclass(cavoid.AvoidanceBurn, cavoid.Burn)
    assert issubclass(cavoid.MultiAvoidanceBurn, cavoid.Burn)
    assert issubclass(cavoid.AggregateAvoidanceBurn, cavoid.Burn)


def test_nlopt_cross_check_finds_the_closed_form_minimum():
    leo = cavoid.find_regime("leo")
    orbit = leo.orbit()
    for t in (1800.0, 3 * 3600.0):
        b = closed_form_burn(orbit, leo.box, t)
        check = cavoid.nlopt_cross_check(b, cavoid.CwTransitionModel(orbit), cavoid.BoxExitCriterion(leo.box))
        assert str(check.nlopt.status) == "ok"
        assert abs(check.rel_gap) <= NLOPT_AGREES_REL
        assert check.rel_gap == check.nlopt.dv_norm_mps / b.dv_norm_mps - 1.0
    # The closed form's impulse on a failed burn: the status alone rules the gap out.
    m = cavoid.box_exit_min_dv(orbit, 3600.0, leo.box)
    failed = cavoid.Burn(cavoid.PlanStatus.failed, 3600.0, m.dv_mps)
    check = cavoid.nlopt_cross_check(failed, cavoid.CwTransitionModel(orbit), cavoid.BoxExitCriterion(leo.box))
    assert np.isnan(check.rel_gap) and check.nlopt.starts > 0


def test_nlopt_cross_check_of_an_exact_pc_burn():
    conj = cavoid.read_conjunction(str(CDM))
    problem = cavoid.AvoidanceProblem(conj, 10.0, cavoid.AvoidanceRequirement.pc_at_most(1e-5), 1)
    b = cavoid.ExactAvoidancePlanner(problem).plan_at(6 * 3600.0)
    assert str(b.status) == "ok"
    check = cavoid.nlopt_cross_check(b, problem.model(), cavoid.PcCriterion(problem))
    assert str(check.nlopt.status) != "failed"
    assert abs(check.rel_gap) <= NLOPT_AGREES_REL


def test_return_after_burn_replayed_in_numpy():
    leo = cavoid.find_regime("leo")
    orbit = leo.orbit()
    window = cavoid.ReturnWindow.after_within(1800.0, 12 * 3600.0)
    conj = cavoid.read_conjunction(str(CDM))
    problem = cavoid.AvoidanceProblem(conj, 10.0, cavoid.AvoidanceRequirement.pc_at_most(1e-4), 1)
    pc_burn = cavoid.ExactAvoidancePlanner(problem).plan_at(6 * 3600.0)
    for reference, burn in ((orbit, closed_form_burn(orbit, leo.box, 7200.0)), (problem.reference_orbit(), pc_burn)):
        after = cavoid.return_after_burn(reference, burn, window)
        ret = after.return_optimum.manoeuvre
        assert str(after.return_optimum.status) == "ok"
        n = reference.mean_motion_radps()
        at_tca, x = replay(n, burn.t_before_tca_s, burn.dv_rtn_mps, ret)
        assert np.linalg.norm(at_tca[:3] - after.state_at_tca[:3]) <= REPLAY_ARRIVAL_REL * np.linalg.norm(at_tca[:3])
        assert np.linalg.norm(x[:3]) + np.linalg.norm(x[3:]) / n <= REPLAY_ARRIVAL_REL * ret.drift_scale_m
        total = np.linalg.norm(burn.dv_rtn_mps) + np.linalg.norm(ret.dv_1_mps) + np.linalg.norm(ret.dv_2_mps)
        assert after.dv_total_mps == pytest.approx(total, rel=1e-14)
    with pytest.raises(cavoid.InvalidArgument, match="has no impulse"):
        cavoid.return_after_burn(orbit, cavoid.Burn(cavoid.PlanStatus.failed, 3600.0, np.zeros(3)), window)
