"""The exception hierarchy: C++ invalid_argument -> InvalidArgument (a ValueError),
no_solution / convergence_error / io_error -> cavoid.Error subclasses that are not."""

import pytest

import cavoid


def test_hierarchy():
    assert issubclass(cavoid.InvalidArgument, ValueError)
    assert issubclass(cavoid.InvalidArgument, cavoid.Error)
    assert issubclass(cavoid.NoSolution, cavoid.Error)
    assert not issubclass(cavoid.NoSolution, ValueError)
    assert issubclass(cavoid.ConvergenceError, cavoid.Error)
    assert not issubclass(cavoid.ConvergenceError, ValueError)
    assert issubclass(cavoid.IntegrationError, cavoid.ConvergenceError)
    assert issubclass(cavoid.IoError, OSError)
    assert issubclass(cavoid.IoError, cavoid.Error)
    assert cavoid.InvalidArgument.__module__ == "cavoid"


def test_invalid_argument_message_names_the_value():
    with pytest.raises(cavoid.InvalidArgument, match="t_min_before_tca_s = -1 is invalid"):
        cavoid.BurnWindow(-1.0, 2.0)
    with pytest.raises(ValueError, match="is empty"):
        cavoid.BurnWindow(3.0, 2.0)


def test_bad_box_and_orbit():
    with pytest.raises(cavoid.InvalidArgument, match="in-track"):
        cavoid.ProximityBox([200.0, 0.0, 1000.0])
    with pytest.raises(cavoid.InvalidArgument, match="semi_major_axis_m"):
        cavoid.CircularOrbit(-7e6)
    with pytest.raises(cavoid.InvalidArgument, match="known|leo"):
        cavoid.find_regime("meo")
    with pytest.raises(cavoid.InvalidArgument):
        cavoid.find_thruster("warp")


def test_no_solution_is_not_value_error():
    ws = cavoid.wang_schaub
    with pytest.raises(cavoid.NoSolution, match="below the minimum"):
        cavoid.plan_three_phase(ws.eq65_state(), ws.eq64_pair(), ws.eq64_request(-1e-9))
    # mu_I >= 0 is bad input, not a missing solution.
    with pytest.raises(cavoid.InvalidArgument):
        cavoid.plan_three_phase(ws.eq65_state(), ws.eq64_pair(), ws.eq64_request(0.01))


def test_planner_bad_problem(leo):
    crit = cavoid.BoxExitCriterion(leo.box)
    with pytest.raises(cavoid.InvalidArgument, match="dv_max"):
        cavoid.solve_nlopt(leo.orbit(), crit, cavoid.ImpulsiveProblem(cavoid.BurnWindow.at(3600.0), -1.0))


def test_reprs(leo):
    m = cavoid.box_exit_min_dv(leo.orbit(), 3600.0, leo.box)
    assert repr(m).startswith("BoxExitManoeuvre(dv_mps=[")
    assert "exit_axis=Axis.radial" in repr(m)
    assert repr(leo.box) == "ProximityBox(half_size_m=[200, 1000, 1000])"
    assert repr(cavoid.BurnWindow(1.0, 2.0)) == "BurnWindow(t_min_before_tca_s=1, t_max_before_tca_s=2)"
    r = cavoid.solve_nlopt(leo.orbit(), cavoid.BoxExitCriterion(leo.box),
                           cavoid.ImpulsiveProblem(cavoid.BurnWindow.at(3600.0)))
    assert repr(r).startswith("NloptResult(status=SolveStatus.ok")
