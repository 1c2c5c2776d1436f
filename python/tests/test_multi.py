"""One burn for several conjunctions from Python: with one conjunction it is the single
planner's burn; with two (the CARA CDM and a synthetic copy 2.5 h later with another
secondary) every Pc after the burn is at most the threshold, checked from the burn itself,
and no single conjunction's minimum is larger."""

import pathlib

import numpy as np
import pytest

import cavoid

ROOT = pathlib.Path(__file__).resolve().parents[2]
DATA = ROOT / "data" / "cdm"
FIRST = DATA / "fixtures" / "xml" / "000038771_conj_000030802_20201216_182131_20201215_171306.xml"
SECOND = DATA / "fixtures" / "several" / "second_secondary.cdm"
MAX_PC = 1e-4
SAME_BURN_REL = 1e-12  # one conjunction: the very same certified planner underneath


def problem(path):
    conj = cavoid.read_conjunction(str(path))
    hbr = cavoid.resolve_hard_body_radius(conj).hbr_m
    return conj, cavoid.AvoidanceProblem(conj, hbr, cavoid.AvoidanceRequirement.pc_at_most(MAX_PC), 1)


def test_one_conjunction_is_the_single_planner():
    _, p = problem(FIRST)
    multi = cavoid.MultiConjunctionPlanner([p], [0.0])
    single = cavoid.ExactAvoidancePlanner(p).plan_at(6 * 3600.0)
    b = multi.plan_at(6 * 3600.0)
    assert b.certified_global
    assert b.dv_norm_mps == pytest.approx(single.dv_norm_mps, rel=SAME_BURN_REL)


def test_two_conjunctions_one_burn():
    c1, p1 = problem(FIRST)
    c2, p2 = problem(SECOND)
    offset = cavoid.utc_seconds_since_2000(c2.tca_utc) - cavoid.utc_seconds_since_2000(c1.tca_utc)
    assert offset == pytest.approx(2.5 * 3600.0)
    multi = cavoid.MultiConjunctionPlanner([p1, p2], [0.0, offset])
    t = 6 * 3600.0
    b = multi.plan_at(t)
    assert b.status == cavoid.AvoidanceStatus.ok
    for p, lead in ((p1, t), (p2, t + offset)):
        miss = p.miss_before_m() + p.miss_from_impulse(lead) @ b.dv_rtn_mps
        assert p.pc(miss).pc <= MAX_PC * (1 + 1e-9)
        single = cavoid.ExactAvoidancePlanner(p).plan_at(lead)
        assert b.dv_norm_mps >= single.dv_norm_mps * (1 - 1e-9)
    assert b.lower_bound_mps <= b.dv_norm_mps * (1 + 1e-9)
    with pytest.raises(cavoid.InvalidArgument):
        multi.plan_at(0.0)
