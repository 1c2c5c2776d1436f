"""Reliability from Python: Pc = 1 for HBR >> sigma (once 0.5), never above 1; CW matrices refuse
n <= 0, NaN and phases beyond 1e9 rad (once NaN matrices); asymmetric covariances refused."""

import numpy as np
import pytest

import cavoid


def test_pc_is_one_when_the_density_sits_inside_a_huge_disk():
    r = cavoid.pc_2d(np.zeros(2), np.eye(2), 1e4)
    assert r.converged
    assert r.pc == 1.0
    assert r.log_pc == 0.0


def test_pc_below_the_smallest_double_is_zero_with_its_logarithm():
    r = cavoid.pc_2d(np.array([30.0, 10.0]), np.diag([4e4, 2.5e3]), 1e-200)
    assert r.converged
    assert r.pc == 0.0
    assert np.isfinite(r.log_pc) and r.log_pc < -900


@pytest.mark.parametrize("n, t", [(0.0, 10.0), (-1e-3, 10.0), (float("nan"), 10.0), (1e-3, float("nan")), (1.0, 2e9)])
def test_cw_matrices_refuse_a_bad_mean_motion_or_time(n, t):
    with pytest.raises(cavoid.InvalidArgument):
        cavoid.cw_stm(n, t)
    with pytest.raises(cavoid.InvalidArgument):
        cavoid.cw_phi_rv(n, np.array([1.0, t]))


def test_an_asymmetric_covariance_is_refused():
    with pytest.raises(cavoid.InvalidArgument, match="asymmetry"):
        cavoid.pc_2d(np.ones(2), np.array([[100.0, 10.0], [10.1, 50.0]]), 5.0)


DATA = __import__("pathlib").Path(__file__).resolve().parents[2] / "data" / "cdm"
METOP = DATA / "cara-pc" / "000038771_conj_000030802_20201216_182131_20201215_171306.cdm"


def test_plan_at_beyond_the_phase_limit_is_refused():
    conj = cavoid.conjunction_from_cdm(cavoid.read_cdm_file(str(METOP)))
    for max_pc in (1e-5, 0.5):  # a burn needed, and none needed (was "not_needed, dv 0")
        planner = cavoid.ExactAvoidancePlanner(
            cavoid.AvoidanceProblem(conj, 10.0, cavoid.AvoidanceRequirement.pc_at_most(max_pc), 1))
        with pytest.raises(cavoid.InvalidArgument, match="orbit phase"):
            planner.plan_at(1e300)


def test_multistart_counts_are_bounded():
    o = cavoid.NloptOptions()
    o.starts_per_branch = 10**9
    with pytest.raises(cavoid.InvalidArgument, match="starts_per_branch"):
        o.validate()


def test_pc_at_most_names_the_api_parameter():
    with pytest.raises(cavoid.InvalidArgument) as e:
        cavoid.AvoidanceRequirement.pc_at_most(2.0).validate()
    assert "max_pc" in str(e.value)
    assert "--max-pc" not in str(e.value)
