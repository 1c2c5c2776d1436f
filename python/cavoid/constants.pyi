"""
Physical constants and limits, SI units.
"""
from __future__ import annotations
__all__: list[str] = ['coulomb_constant_codata', 'debye_factor_zero_beyond', 'earth_equatorial_radius_m', 'gavigan_memo_earth_mu_m3ps2', 'max_burn_phase_rad', 'max_mu_I_over_mu_I_c', 'max_sweep_points', 'max_window_grid_intervals', 'memo_g0_mps2', 'no_shielding', 'pi', 'speed_of_light_mps', 'wang_schaub_coulomb_constant', 'wgs84_earth_mu_m3ps2']
coulomb_constant_codata: float = 8987551792.3
debye_factor_zero_beyond: float = 746.0
earth_equatorial_radius_m: float = 6378137.0
gavigan_memo_earth_mu_m3ps2: float = 398600435600000.0
max_burn_phase_rad: float = 1000000000.0
max_mu_I_over_mu_I_c: float = 100000.0
max_sweep_points: int = 10000000
max_window_grid_intervals: float = 10000000.0
memo_g0_mps2: float = 9.81
no_shielding: float
pi: float = 3.141592653589793
speed_of_light_mps: float = 299792458.0
wang_schaub_coulomb_constant: float = 8990000000.0
wgs84_earth_mu_m3ps2: float = 398600441800000.0
