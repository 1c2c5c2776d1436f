"""The Debye-shielded flight by quadrature against CVODE (two independent integrations),
the Debye-length sweep in one call against single flights, and errors."""

import numpy as np
import pytest

import cavoid

ws = cavoid.wang_schaub
# Quadrature and CVODE are held to 1e-9 m by the C++ suite (shielded_flight tests).
QUAD_VS_CVODE_M = 1e-9


@pytest.fixture(scope="module")
def ideal():
    return cavoid.plan_three_phase(ws.eq65_state(), ws.eq64_pair(), ws.eq64_request(-0.01))


def test_quadrature_against_cvode(ideal):
    quad = cavoid.fly_schedule_shielded(ideal, 50.0)
    tight = cavoid.SimulationOptions()
    tight.formulation = cavoid.Formulation.cowell
    tight.cvode = cavoid.CvodeOptions(relative_tolerance=1e-14, absolute_tolerance=1e-15)
    cvode = cavoid.simulate_schedule(ideal, 50.0, tight)
    assert quad.r_min_m == pytest.approx(cvode.r_min_m, abs=QUAD_VS_CVODE_M)
    assert np.linalg.norm(quad.at_E.r_m - cvode.at_E.r_m) <= 10 * QUAD_VS_CVODE_M
    assert len(quad.phases) == 3 and quad.phases[1].method == cavoid.PhaseMethod.quadrature
    as_result = cavoid.fly_schedule(ideal, 50.0, cavoid.FlightIntegrator.quadrature)
    assert as_result.r_min_m == quad.r_min_m


def test_phase_conserves_energy_and_momentum(ideal):
    start = ideal.at_A
    p = cavoid.propagate_shielded_phase(start, ideal.mu_I_m3ps2, 50.0, ideal.t_B_s)
    r, v = p.at_end.r_m, p.at_end.v_mps
    # Yukawa potential U = -mu exp(-r/lambda) / r (shielded_flight.hpp), in NumPy.
    energy = 0.5 * v @ v - ideal.mu_I_m3ps2 * np.exp(-np.linalg.norm(r) / 50.0) / np.linalg.norm(r)
    assert energy == pytest.approx(p.energy_m2ps2, rel=1e-10)
    assert np.linalg.norm(np.cross(r, v)) == pytest.approx(p.h_m2ps, rel=1e-10)


def test_debye_sweep_in_one_call(ideal):
    grid = cavoid.DebyeSweepGrid(20.0, 2000.0, 25, log_spacing=True)
    table = cavoid.sweep_debye_length(ideal, ws.eq64_pair(), 15.0, 7.0, grid)
    assert table["debye_m"].shape == (25,)
    np.testing.assert_allclose(table["debye_m"], np.geomspace(20.0, 2000.0, 25), rtol=1e-12)
    for k in (0, 12, 24):
        single = cavoid.fly_schedule(ideal, float(table["debye_m"][k]))
        assert table["r_min_m"][k] == single.r_min_m
    # Shielding weakens the force: the closest approach falls below gamma r_s, less so for
    # longer Debye lengths.
    assert np.all(table["r_min_m"] < 7.0) and np.all(np.diff(table["r_min_m"]) > 0)
    with pytest.raises(cavoid.InvalidArgument):
        cavoid.DebyeSweepGrid(100.0, 10.0, 5)
