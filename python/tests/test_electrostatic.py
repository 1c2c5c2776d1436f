"""Three-phase charge schedule: plan, costs, CVODE flight, compensation and the whole
encounter, checked against NumPy versions of the closed forms (Eqs. 6, 53, 66, Theorem 3,
straight-line drift) and against each other (CVODE against conics)."""

import numpy as np
import pytest

import cavoid

ws = cavoid.wang_schaub
# CVODE at the default tolerances against the conic solution (C++ charged_simulation tests).
CVODE_VS_CONIC_M = 1e-9
# The t_B search stops at 1e-11 relative to gamma r_s (ScheduleRequest.relative_tolerance).
PLAN_REL = 1e-10


@pytest.fixture(scope="module")
def ideal():
    return cavoid.plan_three_phase(ws.eq65_state(), ws.eq64_pair(), ws.eq64_request(-0.01))


def test_eq6_charge_product():
    pair = ws.eq64_pair()
    q = pair.charge_product_from_mu(-0.01)
    assert q == pytest.approx(0.01 * 50 * 50 / (8.99e9 * 100), rel=1e-15)
    assert q * 1e12 == pytest.approx(27.81, abs=0.005)  # the paper's 27.81 uC^2
    assert pair.mu_from_charge_product(q) == pytest.approx(-0.01, rel=1e-15)


def test_trigger_point_against_straight_line():
    rel = ws.eq65_state().relative()
    p = cavoid.find_trigger_point(rel, 15.0)
    r0, v = rel.r_m, rel.v_mps
    # |r0 + v t| = 15, the earlier root of a quadratic.
    a, b, c = v @ v, 2 * r0 @ v, r0 @ r0 - 15.0**2
    t_a = (-b - np.sqrt(b * b - 4 * a * c)) / (2 * a)
    assert p.t_A_s == pytest.approx(t_a, rel=1e-12)
    assert p.impact_parameter_m == pytest.approx(3.0, rel=1e-12)
    np.testing.assert_allclose(p.at_A.r_m, r0 + v * t_a, rtol=1e-12)


def test_circular_mu_I_eq53():
    p = cavoid.find_trigger_point(ws.eq65_state().relative(), 15.0)
    r_o, rho, d, v0 = 15.0, 7.0, 3.0, 0.02
    want = r_o * v0**2 * (d**2 - rho**2) / (2 * rho * (r_o - rho))
    assert cavoid.circular_mu_I(p.at_A, rho) == pytest.approx(want, rel=1e-12)


def test_critical_impact_parameter():
    assert cavoid.critical_impact_parameter_m(15.0, 5.0) == pytest.approx(5 * np.sqrt(15 / 35), rel=1e-15)
    assert cavoid.critical_impact_parameter_m(15.0, 5.0) == pytest.approx(3.2733, abs=5e-5)


def test_schedule_structure_and_costs(ideal):
    s = ideal
    assert s.branch == cavoid.ScheduleBranch.periapsis
    assert s.r_D_m == pytest.approx(7.0, rel=PLAN_REL)
    assert s.t_III_s == s.t_B_s and s.Q_III_c2 == s.Q_I_c2
    assert s.Q_I_c2 > 0 > s.Q_II_c2
    pair = ws.eq64_pair()
    assert s.Q_II_c2 == pytest.approx(pair.charge_product_from_mu(s.mu_II_m3ps2), rel=1e-14)
    j1 = max(abs(s.Q_I_c2), abs(s.Q_II_c2), abs(s.Q_III_c2))
    j2 = (s.t_B_s * abs(s.Q_I_c2) + s.t_II_s * abs(s.Q_II_c2) + s.t_III_s * abs(s.Q_III_c2)) / (
        s.t_B_s + s.t_II_s + s.t_III_s)
    assert s.J1_c2() == pytest.approx(j1, rel=1e-15)
    assert s.J2_c2() == pytest.approx(j2, rel=1e-14)
    assert "ChargeSchedule(branch='periapsis'" in repr(s)


def test_flight_without_shielding_matches_conics(ideal):
    samples = []
    opts = cavoid.SimulationOptions()
    opts.sample_interval_s = 100.0
    opts.on_sample = samples.append
    r = cavoid.simulate_schedule(ideal, cavoid.constants.no_shielding, opts)
    assert r.r_min_m == pytest.approx(ideal.r_min_ideal_m, abs=CVODE_VS_CONIC_M)
    assert np.linalg.norm(r.at_E.r_m - ideal.at_E.r_m) <= CVODE_VS_CONIC_M
    phases = [s.phase for s in samples]
    assert phases[0] == 1 and phases[-1] == 3 and phases == sorted(phases)
    t = [s.t_from_A_s for s in samples]
    assert t == sorted(t)
    # Encke's deviation is identically zero without shielding; Cowell integrates r'' = a(r)
    # itself, at the tight tolerances of the C++ suite's independent reference.
    cowell = cavoid.SimulationOptions()
    cowell.formulation = cavoid.Formulation.cowell
    cowell.cvode = cavoid.CvodeOptions(relative_tolerance=1e-14, absolute_tolerance=1e-15)
    rc = cavoid.simulate_schedule(ideal, cavoid.constants.no_shielding, cowell)
    assert rc.r_min_m == pytest.approx(r.r_min_m, abs=CVODE_VS_CONIC_M)


def test_debye_undershoot_and_compensation(ideal):
    r = cavoid.simulate_schedule(ideal, 50.0)
    # The paper's Fig. 11: 0.254 m below gamma r_s, printed to 1 mm.
    assert 7.0 - r.r_min_m == pytest.approx(0.254, abs=5e-4)
    c = cavoid.compensate_debye(ideal, ws.eq64_pair(), 15.0, 7.0, 50.0)
    assert c.converged, c.message
    assert c.check.r_min_m == pytest.approx(7.0, abs=1e-6)
    assert np.linalg.norm(c.check.at_E.r_m) == pytest.approx(15.0, abs=1e-6)
    assert c.extra_J2_c2 > 0
    with pytest.raises(cavoid.InvalidArgument):
        cavoid.simulate_schedule(ideal, -1.0)
    with pytest.raises(cavoid.InvalidArgument):
        cavoid.compensate_debye(ideal, ws.eq64_pair(), 15.0, 7.0, -3.0)


def test_mu_I_optimum_j1_beats_a_sweep():
    o = cavoid.optimise_mu_I(ws.eq67_state(), ws.eq64_pair(), ws.eq64_request(), cavoid.ChargeCost.j1)
    assert not o.on_lower_edge and not o.on_upper_edge
    assert o.schedule.Q_I_c2 == pytest.approx(abs(o.schedule.Q_II_c2), rel=1e-6)
    sweep = cavoid.sweep_mu_I(ws.eq67_state(), ws.eq64_pair(), ws.eq64_request(), 0.0, 0.0, 60)
    assert len(sweep) >= 55
    assert min(p.schedule.J1_c2() for p in sweep) >= o.cost_c2 * (1 - 1e-9)


def test_impact_parameter_sweep():
    pts = cavoid.sweep_impact_parameter(ws.eq62_state(1.0), ws.eq64_pair(),
                                        cavoid.ScheduleRequest(r_s_m=ws.eq62_r_s_m), 0.5, 4.5, 9, [1.5, 2.0])
    circular = [p for p in pts if p.circular]
    assert len(circular) == 9
    assert all(p.Q_I_c2 > 0 for p in pts)


def test_encounter_barycentre_is_uniform(ideal):
    pair = ws.eq64_pair()
    result, track = cavoid.fly_encounter(ws.eq65_state(), pair, ideal, cavoid.constants.no_shielding, 20.0)
    assert result.r_min_m == pytest.approx(7.0, abs=1e-6)
    phase, t = track["phase"], track["t_s"]
    assert phase[0] == 0 and phase[-1] == 4 and np.all(np.diff(phase) >= 0)
    assert np.all(np.diff(t) >= 0)
    np.testing.assert_allclose(track["r2_m"] - track["r1_m"], track["relative_r_m"], atol=1e-12)
    cm = (pair.m1_kg * track["r1_m"] + pair.m2_kg * track["r2_m"]) / (pair.m1_kg + pair.m2_kg)
    s = ws.eq65_state()
    cm0 = (pair.m1_kg * s.r1_m + pair.m2_kg * s.r2_m) / (pair.m1_kg + pair.m2_kg)
    vcm = (pair.m1_kg * s.v1_mps + pair.m2_kg * s.v2_mps) / (pair.m1_kg + pair.m2_kg)
    np.testing.assert_allclose(cm, cm0 + np.outer(t, vcm), atol=1e-9)
    assert len(t) <= cavoid.encounter_sample_count(ideal, 20.0) + 3
