"""cavoid.impulsive: The Gavigan (2013) memo's kernels for an impulsive burn (C++ include/cavoid/impulsive/): the
proximity box, the closed-form box exit, the memo's cases, the rocket equation and thrusters.

The same objects as at the top level of cavoid (which keeps every name).
"""

from ._cavoid import (  # noqa: F401
    Axis,
    BoxExitArrays,
    BoxExitManoeuvre,
    BoxExitWindowOptimum,
    PropellantModel,
    ProximityBox,
    RegimePreset,
    Thruster,
    box_exit_min_dv,
    box_exit_window_optimum,
    exhaust_velocity_mps,
    find_regime,
    find_thruster,
    intrack_theory_dv_mps,
    memo_orbit_from_altitude,
    propellant_from_final_mass_kg,
    propellant_from_initial_mass_kg,
    regime_presets,
    thruster_catalogue,
    thruster_names,
)

__all__ = [
    "Axis",
    "BoxExitArrays",
    "BoxExitManoeuvre",
    "BoxExitWindowOptimum",
    "PropellantModel",
    "ProximityBox",
    "RegimePreset",
    "Thruster",
    "box_exit_min_dv",
    "box_exit_window_optimum",
    "exhaust_velocity_mps",
    "find_regime",
    "find_thruster",
    "intrack_theory_dv_mps",
    "memo_orbit_from_altitude",
    "propellant_from_final_mass_kg",
    "propellant_from_initial_mass_kg",
    "regime_presets",
    "thruster_catalogue",
    "thruster_names",
]
