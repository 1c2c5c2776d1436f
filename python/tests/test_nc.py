"""Nc2D and Nc3D against CARA's values on a real CDM, and a burn sized on
Nc2D whose Nc2D after is at the threshold."""

import csv
import pathlib

import pytest

import cavoid

ROOT = pathlib.Path(__file__).resolve().parents[2]
CARA = ROOT / "data" / "cdm" / "cara-pc"
# CARA's own tests accept Nc2D and Nc3D to 1e-3 relative (docs/conjunction.md).
CARA_REL = 1e-3


def row(prefix):
    with open(CARA / "expected.csv", newline="") as f:
        return next(r for r in csv.DictReader(f) if r["file"].startswith(prefix))


def test_nc2d_nc3d_match_cara():
    r = row("000020580")
    conj = cavoid.read_conjunction(str(CARA / r["file"]))
    hbr = float(r["HBR_m"])
    n2 = cavoid.nc2d(conj, hbr)
    n3 = cavoid.nc3d(conj, hbr)
    assert n2.converged and n2.status == "converged"
    assert n3.converged
    assert n2.nc == pytest.approx(float(r["Nc2D"]), rel=CARA_REL)
    assert n3.nc == pytest.approx(float(r["Nc3D"]), rel=CARA_REL)


def test_burn_sized_on_nc2d():
    r = row("000020580")
    conj = cavoid.read_conjunction(str(CARA / r["file"]))
    max_pc = 1e-5
    problem = cavoid.AvoidanceProblem(conj, float(r["HBR_m"]), cavoid.AvoidanceRequirement.pc_at_most(max_pc), 1)
    b = cavoid.plan_pc_method_burn(problem, conj, "nc2d", 3600.0)
    assert b.method == "nc2d"
    assert b.pc_before > max_pc
    # The bisection's tolerance (scale_tolerance 1e-4) leaves Pc within 1e-3 below max_pc.
    assert max_pc * (1 - 1e-3) <= b.pc_after <= max_pc
    assert b.burn.dv_norm_mps > 0
    with pytest.raises(cavoid.InvalidArgument):
        cavoid.plan_pc_method_burn(problem, conj, "3d", 3600.0)
