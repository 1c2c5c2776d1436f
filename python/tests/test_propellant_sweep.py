"""Thrusters and propellant (memo Eqs. 2, 7-9) against NumPy, and run_sweep's columns
against the vectorised closed form (and, when the C++ CLI is at hand, its CSV)."""

import csv
import io
import os
import subprocess

import numpy as np
import pytest

import cavoid


def test_catalogue():
    names = [t.name for t in cavoid.thruster_catalogue()]
    assert names == ["cold-gas", "solid", "mems", "monopropellant", "bipropellant", "electric"]
    cold = cavoid.find_thruster("cold-gas")
    assert cold.exhaust_velocity_max_mps() == pytest.approx(cold.isp_max_s * 9.81, rel=1e-15)


def test_propellant_vectorised_against_numpy():
    dv = np.array([0.0, 1e-9, 0.05, 10.0, 3000.0])
    ve, m0 = 2000.0, 100.0
    # Eqs. (7)-(9) in NumPy, with expm1 as 1 - exp(-1e-9 / ve) would lose 5 digits.
    np.testing.assert_allclose(cavoid.propellant_from_initial_mass_kg(dv, ve, m0), -m0 * np.expm1(-dv / ve),
                               rtol=1e-12)
    np.testing.assert_allclose(cavoid.propellant_from_final_mass_kg(dv, ve, m0), m0 * np.expm1(dv / ve),
                               rtol=1e-12)
    np.testing.assert_allclose(cavoid.exhaust_velocity_mps(np.array([60.0, 300.0])), [588.6, 2943.0], rtol=1e-15)
    with pytest.raises(cavoid.InvalidArgument, match="dv_mps"):
        cavoid.propellant_from_initial_mass_kg(np.array([1.0, -1.0]), ve, m0)


def test_run_sweep_columns(leo):
    case = cavoid.SweepCase("leo", leo.orbit(), leo.box)
    settings = cavoid.SweepSettings()
    settings.window = cavoid.BurnWindow(180.0, 6 * 3600.0)
    settings.step_s = 60.0
    settings.thruster = cavoid.find_thruster("cold-gas")
    settings.mass_kg = 50.0
    table = cavoid.run_sweep(case, settings)
    t = settings.burn_times_s()
    assert len(t) == settings.point_count()
    np.testing.assert_array_equal(table["t_before_tca_s"], t)
    a = cavoid.box_exit_min_dv(leo.orbit(), t, leo.box)
    np.testing.assert_array_equal(table["dv_min_mps"], a.dv_norm_mps)
    np.testing.assert_array_equal(table["dv_mps"], a.dv_mps)
    np.testing.assert_array_equal(table["exit_axis"], a.exit_axis)
    np.testing.assert_allclose(table["ddv_dt_mps_per_h"], a.ddv_dt_mps_per_s * 3600.0, rtol=1e-15)
    ve = settings.thruster.exhaust_velocity_max_mps()
    np.testing.assert_allclose(table["propellant_kg"], 50.0 * -np.expm1(-a.dv_norm_mps / ve), rtol=1e-14)
    assert "dv_nlopt_mps" not in table


def test_run_sweep_with_nlopt(leo):
    case = cavoid.SweepCase("leo", leo.orbit(), leo.box)
    settings = cavoid.SweepSettings()
    settings.window = cavoid.BurnWindow(1800.0, 3600.0)
    settings.step_s = 600.0
    settings.method = cavoid.SweepMethod.both
    table = cavoid.run_sweep(case, settings)
    assert table["nlopt_status"] == ["ok"] * 4
    assert np.all(np.abs(table["nlopt_rel_gap"]) < 1e-7)


def test_run_sweep_too_many_points(leo):
    settings = cavoid.SweepSettings()
    settings.step_s = 1e-3
    with pytest.raises(cavoid.InvalidArgument, match="more than the limit of 10000000 rows"):
        cavoid.run_sweep(cavoid.SweepCase("leo", leo.orbit(), leo.box), settings)


@pytest.mark.skipif(not os.environ.get("CAVOID_SWEEP_EXE"), reason="CAVOID_SWEEP_EXE (cavoid-sweep) not given")
def test_against_cavoid_sweep_csv(leo):
    """The C++ CLI's CSV (shortest round-trip decimals) against the bindings' columns."""
    out = subprocess.run([os.environ["CAVOID_SWEEP_EXE"], "--regime", "leo", "--from-h", "2", "--to-h", "0.05",
                          "--step-s", "60", "--out", "-", "--quiet"], check=True, capture_output=True, text=True)
    rows = list(csv.DictReader(io.StringIO(out.stdout)))
    settings = cavoid.SweepSettings()
    settings.window = cavoid.BurnWindow(0.05 * 3600.0, 2 * 3600.0)
    settings.step_s = 60.0
    table = cavoid.run_sweep(cavoid.SweepCase("leo", leo.orbit(), leo.box), settings)
    assert len(rows) == len(table["t_before_tca_s"])
    np.testing.assert_array_equal([float(r["t_before_tca_s"]) for r in rows], table["t_before_tca_s"])
    np.testing.assert_array_equal([float(r["dv_min_mps"]) for r in rows], table["dv_min_mps"])
    np.testing.assert_array_equal([float(r["dv_radial_mps"]) for r in rows], table["dv_mps"][:, 0])
    names = ["radial", "intrack", "crosstrack"]
    assert [r["exit_axis"] for r in rows] == [names[k] for k in table["exit_axis"]]
