"""
cavoid: spacecraft collision-avoidance manoeuvre planning (Gavigan 2013 impulsive CW box exit, Wang & Schaub 2009 electrostatic three-phase charge schedule). SI units (m, s, kg, C) unless a name says otherwise; CW / RTN frame x radial, y in-track, z cross-track.
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import typing
from . import constants
from . import wang_schaub
class Error(Exception):
    """Base class of every error cavoid raises."""
class InvalidArgument(Error, ValueError):
    """A value outside a function's documented domain; the message names the value."""
class NoSolution(Error):
    """Valid input for which the requested solution does not exist."""
class ConvergenceError(Error):
    """An iterative method did not reach its tolerance."""
class IntegrationError(ConvergenceError):
    """The ODE integrator (CVODE) failed."""
class IoError(Error, OSError):
    """Reading or writing a file failed."""
__all__: list[str] = ['AggregateAvoidanceBurn', 'AggregatePcOptions', 'AggregatePcPlanner', 'AvoidanceBurn', 'AvoidanceProblem', 'AvoidanceRequirement', 'AvoidanceStatus', 'Axis', 'BlackoutWindow', 'BoxExitArrays', 'BoxExitCriterion', 'BoxExitManoeuvre', 'BoxExitWindowOptimum', 'Burn', 'BurnVerifier', 'BurnWindow', 'Cdm', 'CdmBlock', 'CdmEntry', 'CdmObject', 'ChargeCost', 'ChargeSchedule', 'ChargedPair', 'CircularOrbit', 'CompensatedSchedule', 'CompensationOptions', 'Conjunction', 'ConjunctionObject', 'ConjunctionPc', 'ConvergenceError', 'CvodeOptions', 'CwReturn', 'CwTransitionModel', 'DebyeSweepGrid', 'DebyeSweepOptions', 'Dynamics', 'EncounterGeometry', 'Error', 'ExactAvoidanceOptions', 'ExactAvoidancePlanner', 'ExecutionError', 'ExecutionErrorBurn', 'ExecutionErrorOptions', 'ExecutionErrorPlanner', 'FixedAxisBurn', 'FixedAxisPlanner', 'FlightIntegrator', 'Formulation', 'HardBodyRadius', 'ImpactParameterPoint', 'ImpulsiveProblem', 'IntegrationError', 'InvalidArgument', 'IoError', 'KeplerState', 'LinearTransitionModel', 'MissConvention', 'MuIOptimum', 'MuIPoint', 'MultiAvoidanceBurn', 'MultiAvoidanceOptions', 'MultiConjunctionOutcome', 'MultiConjunctionPlanner', 'Nc2dResult', 'Nc3dResult', 'NloptCrossCheck', 'NloptOptions', 'NloptResult', 'NoSolution', 'OperationalConstraints', 'Pc2dKernel', 'Pc2dOptions', 'Pc2dResult', 'Pc2dUsage', 'PcCriterion', 'PcDilution', 'PcMethodBurn', 'PcMethodConstraints', 'PcMethodSeveralBurn', 'PcMethodSeveralConstrainedBurn', 'PcMethodSeveralConstraints', 'PcMonteCarloResult', 'PcRecommendation', 'PcRestitutionOptions', 'PcRestitutionPlan', 'PhaseMethod', 'PlanStatus', 'PropellantModel', 'ProximityBox', 'QuadratureTolerance', 'RefinedBurn', 'RefinedSeveralBurn', 'RegimePreset', 'RestitutionOptions', 'RestitutionPlan', 'ReturnAfterBurn', 'ReturnOptimum', 'ReturnSearchOptions', 'ReturnWindow', 'RobustDebyeRequest', 'RobustSchedule', 'ScheduleBranch', 'ScheduleRequest', 'SeveralBurnVerifier', 'SeveralConjunctions', 'SeveralExecutionErrorBurn', 'SeveralExecutionErrorOptions', 'SeveralExecutionErrorPlanner', 'ShieldedFlight', 'ShieldedFlightOptions', 'ShieldedPhase', 'SimulationOptions', 'SimulationResult', 'SolveStatus', 'SweepCase', 'SweepMethod', 'SweepPointStatus', 'SweepSettings', 'TcaCriterion', 'Thruster', 'TrajectorySample', 'TriggerPoint', 'TwoCraftState', 'VerificationOptions', 'VerifiedEncounter', 'WorstDebye', 'aggregate_pc', 'box_exit_min_dv', 'box_exit_window_optimum', 'burn_covariance_rtn', 'burn_state_covariance_at_tca', 'circular_mu_I', 'compensate_debye', 'conjunction_from_cdm', 'conjunction_pc', 'constants', 'constrained_best_in', 'constrained_plan_at', 'critical_impact_parameter_m', 'cw_derivative', 'cw_phi_rr', 'cw_phi_rv', 'cw_phi_vr', 'cw_phi_vv', 'cw_propagate', 'cw_return', 'cw_state_at_tca_after_impulse', 'cw_stm', 'debye_factor', 'earth_rotation_rate_radps', 'encounter_geometry', 'encounter_sample_count', 'exhaust_velocity_mps', 'find_regime', 'find_thruster', 'find_trigger_point', 'fly_encounter', 'fly_schedule', 'fly_schedule_shielded', 'intrack_theory_dv_mps', 'linear_violation_slope', 'make_transition_model', 'make_verifier', 'max_debye_sweep_points', 'maximum_relative_speed_mps', 'memo_orbit_from_altitude', 'minimum_phase_I_charge_product_c2', 'nc2d', 'nc3d', 'nlopt_cross_check', 'optimise_mu_I', 'optimise_return', 'optimize_mu_I', 'parse_cdm', 'parse_dynamics', 'parse_thrust_axis', 'pc_2d', 'pc_2d_usage', 'pc_after_burn_with_error', 'pc_dilution', 'pc_monte_carlo', 'pc_with_execution_error', 'plan_and_verify', 'plan_avoidance_then_return', 'plan_debye_robust', 'plan_minimum_total', 'plan_pc_avoidance_then_return', 'plan_pc_best_time_by_total', 'plan_pc_method_axis_burn', 'plan_pc_method_burn', 'plan_pc_method_constrained_burn', 'plan_pc_method_several_burn', 'plan_pc_method_several_constrained_burn', 'plan_pc_minimum_total', 'plan_pc_return_after_burn', 'plan_three_phase', 'propagate_shielded_phase', 'propellant_from_final_mass_kg', 'propellant_from_initial_mass_kg', 'read_cdm_file', 'read_conjunction', 'recommend_pc', 'recompute_relative_state', 'regime_presets', 'resolve_hard_body_radius', 'return_after_burn', 'return_grid_intervals', 'rtn_to_inertial', 'run_sweep', 'sample_schedule_shielded', 'several_conjunctions', 'simulate_schedule', 'solve_avoidance_nlopt', 'solve_nlopt', 'sweep_avoidance', 'sweep_debye_length', 'sweep_impact_parameter', 'sweep_mu_I', 'thruster_catalogue', 'thruster_names', 'to_simulation_result', 'utc_seconds_since_2000', 'wang_schaub', 'worst_debye_length', 'write_cdm_kvn']
class Axis:
    """
    CW frame axes in state order: radial (x), intrack (y), crosstrack (z).
    
    Members:
    
      radial
    
      intrack
    
      crosstrack
    """
    __members__: typing.ClassVar[dict[str, Axis]]
    crosstrack: typing.ClassVar[Axis]
    intrack: typing.ClassVar[Axis]
    radial: typing.ClassVar[Axis]
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: int) -> None:
        ...
    def __int__(self) -> int:
        ...
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: int) -> None:
        ...
    @typing.overload
    def __str__(self) -> str:
        ...
    @typing.overload
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class ProximityBox:
    """
    Proximity box centred on the un-manoeuvred position: half sizes [m] along radial, in-track, cross-track (memo Table 1).
    """
    def __init__(self, half_size_m: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]) -> None:
        """
        half_size_m: (3,) half sizes [m], each finite and > 0 (else InvalidArgument).
        """
    def __repr__(self) -> str:
        ...
    def half_size(self, axis: Axis) -> float:
        """
        Half size [m] along `axis`.
        """
    def is_outside(self, r_m: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]], relative_tolerance: float = 0.0) -> bool:
        """
        Memo Eq. (4): True when some |r_i| [m] >= half size i (1 - relative_tolerance).
        """
    def validate(self) -> None:
        """
        Raises InvalidArgument unless every half size is finite and > 0.
        """
    @property
    def half_size_m(self) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        """
        (3,) half sizes [m]: radial, in-track, cross-track.
        """
    @half_size_m.setter
    def half_size_m(self, arg0: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]) -> None:
        ...
class CircularOrbit:
    """
    Circular reference orbit: semi-major axis [m], gravitational parameter [m^3/s^2] (default WGS-84 Earth).
    """
    @staticmethod
    def from_altitude(altitude_m: float, body_radius_m: float = 6378137.0, mu_m3ps2: float = 398600441800000.0) -> CircularOrbit:
        """
        Circular orbit at altitude_m [m] above a sphere of body_radius_m [m] (default WGS-84 Earth).
        """
    def __init__(self, semi_major_axis_m: float, mu_m3ps2: float = 398600441800000.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def mean_motion_radps(self) -> float:
        """
        Mean motion n = sqrt(mu / a^3) [rad/s].
        """
    def period_s(self) -> float:
        """
        Orbital period 2 pi / n [s].
        """
    def validate(self) -> None:
        ...
    @property
    def mu_m3ps2(self) -> float:
        """
        [m^3/s^2]
        """
    @mu_m3ps2.setter
    def mu_m3ps2(self, arg0: float) -> None:
        ...
    @property
    def semi_major_axis_m(self) -> float:
        """
        [m]
        """
    @semi_major_axis_m.setter
    def semi_major_axis_m(self, arg0: float) -> None:
        ...
class BurnWindow:
    """
    Burn times t in [t_min_before_tca_s, t_max_before_tca_s], seconds BEFORE TCA (0 < t_min <= t_max; equal ends: a fixed burn time).
    """
    @staticmethod
    def at(t_before_tca_s: float) -> BurnWindow:
        """
        A fixed burn time [s before TCA].
        """
    def __init__(self, t_min_before_tca_s: float, t_max_before_tca_s: float) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def contains(self, t_before_tca_s: float) -> bool:
        ...
    def is_fixed(self) -> bool:
        ...
    def length_s(self) -> float:
        """
        t_max - t_min [s].
        """
    def validate(self, what: str = 'burn window') -> None:
        ...
    @property
    def t_max_before_tca_s(self) -> float:
        """
        Earliest burn [s before TCA].
        """
    @t_max_before_tca_s.setter
    def t_max_before_tca_s(self, arg0: float) -> None:
        ...
    @property
    def t_min_before_tca_s(self) -> float:
        """
        Burn closest to TCA [s before TCA].
        """
    @t_min_before_tca_s.setter
    def t_min_before_tca_s(self, arg0: float) -> None:
        ...
class KeplerState:
    """
    A position [m] and velocity [m/s] (relative or inertial).
    """
    def __init__(self, r_m: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]], v_mps: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def r_m(self) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        """
        (3,) position [m]
        """
    @r_m.setter
    def r_m(self, arg0: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]) -> None:
        ...
    @property
    def v_mps(self) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        """
        (3,) velocity [m/s]
        """
    @v_mps.setter
    def v_mps(self, arg0: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]) -> None:
        ...
class LinearTransitionModel:
    """
    Linear relative-motion model for a planner: r_tca = B(t) dv for one impulse dv [m/s] given t seconds before TCA (and v_tca = D(t) dv). Subclass it in Python and override name, position_from_impulse, position_from_impulse_rate, velocity_from_impulse and time_scale_s to plan with your own dynamics.
    """
    def __init__(self) -> None:
        ...
    def name(self) -> str:
        ...
    def position_from_impulse(self, t_before_tca_s: float) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[3]], numpy.dtype[numpy.float64]]:
        """
        B(t) [s], (3, 3): position at TCA [m] per unit impulse [m/s].
        """
    def position_from_impulse_rate(self, t_before_tca_s: float) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[3]], numpy.dtype[numpy.float64]]:
        """
        dB/dt (dimensionless), (3, 3).
        """
    def time_scale_s(self) -> float:
        """
        Time scale of B(t) [s] (CW: 1/n).
        """
    def velocity_from_impulse(self, t_before_tca_s: float) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[3]], numpy.dtype[numpy.float64]]:
        """
        D(t) (dimensionless), (3, 3): inertial velocity change at TCA [m/s] per unit impulse [m/s], on the axes of position_from_impulse.
        """
class CwTransitionModel(LinearTransitionModel):
    """
    Clohessy-Wiltshire about a circular orbit: B(t) = Phi_rv(t), dB/dt = Phi_vv(t).
    """
    def __init__(self, orbit: CircularOrbit) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def mean_motion_radps(self) -> float:
        """
        [rad/s]
        """
    def orbit(self) -> CircularOrbit:
        ...
class TcaCriterion:
    """
    What a manoeuvre must achieve at TCA: a union of branches g_k(r_tca) <= 0 (r_tca [m], CW frame). Subclass it in Python and override name, branch_count, branch_label and branch_constraint (which returns (g, grad) with grad = dg/dr [1/m], shape (3,)); optionally branch_is_affine and mirror_of. solve_nlopt then optimises it in C++.
    """
    def __init__(self) -> None:
        ...
    def branch_constraint(self, branch: int, r_tca_m: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]) -> tuple:
        """
        (g, grad): g_k(r) (dimensionless, <= 0 where branch k holds) and dg_k/dr [1/m], shape (3,).
        """
    def branch_count(self) -> int:
        ...
    def branch_is_affine(self, branch: int) -> bool:
        ...
    def branch_label(self, branch: int) -> str:
        ...
    def is_satisfied(self, r_tca_m: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]], tolerance: float = 0.0) -> bool:
        ...
    def mirror_of(self, branch: int) -> int | None:
        """
        j < k when branch k is branch j seen through r -> -r, else None.
        """
    def name(self) -> str:
        ...
class BoxExitCriterion(TcaCriterion):
    """
    Memo Eq. (4): |r_i| >= p_i for some axis i; branch 2i is the + face of axis i, 2i+1 the - face.
    """
    def __init__(self, box: ProximityBox) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def box(self) -> ProximityBox:
        ...
class ConjunctionObject:
    """
    One object of a conjunction at TCA, inertial frame, SI units; covariance in its RTN frame [m^2, m^2/s, m^2/s^2].
    """
    designator: str
    name: str
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def covariance_rtn(self) -> numpy.ndarray[tuple[typing.Literal[6], typing.Literal[6]], numpy.dtype[numpy.float64]]:
        """
        (6, 6) RTN covariance
        """
    @covariance_rtn.setter
    def covariance_rtn(self, arg0: numpy.ndarray[tuple[typing.Literal[6], typing.Literal[6]], numpy.dtype[numpy.float64]]) -> None:
        ...
    @property
    def hbr_m(self) -> float | None:
        """
        Hard-body radius [m] or None
        """
    @hbr_m.setter
    def hbr_m(self, arg0: float | None) -> None:
        ...
    @property
    def r_m(self) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        """
        (3,) position at TCA [m]
        """
    @r_m.setter
    def r_m(self, arg0: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]) -> None:
        ...
    @property
    def v_mps(self) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        """
        (3,) velocity at TCA [m/s]
        """
    @v_mps.setter
    def v_mps(self, arg0: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]) -> None:
        ...
class Conjunction:
    """
    A conjunction at TCA as a CDM gives it, SI units, inertial frame.
    """
    message_id: str
    object1: ConjunctionObject
    object2: ConjunctionObject
    ref_frame: str
    source: str
    tca_utc: str
    warnings: list[str]
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def hbr_comment_m(self) -> float | None:
        """
        Combined HBR [m] from a COMMENT line, or None
        """
    @hbr_comment_m.setter
    def hbr_comment_m(self, arg0: float | None) -> None:
        ...
class BoxExitManoeuvre:
    """
    Closed-form minimum box-exit impulse at one burn time.
    """
    def __repr__(self) -> str:
        ...
    @property
    def ddv_dt_mps_per_s(self) -> float:
        """
        d|dv| / d(t_before_tca) [m/s per s]: negative where waiting costs delta-v.
        """
    @property
    def dv_mps(self) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        """
        (3,) optimal impulse [m/s], CW frame at the burn; -dv_mps (the - face) costs the same.
        """
    @property
    def dv_norm_mps(self) -> float:
        """
        |dv| [m/s] = min_i p_i / |a_i|.
        """
    @property
    def exit_axis(self) -> Axis:
        """
        Face reached: the axis with the smallest p_i / |a_i|.
        """
class BoxExitArrays:
    """
    box_exit_min_dv over an array of burn times, as arrays of the burn-time array's shape.
    """
    def __len__(self) -> int:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def ddv_dt_mps_per_s(self) -> numpy.ndarray[typing.Any, numpy.dtype[numpy.float64]]:
        """
        d|dv|/dt [m/s per s]
        """
    @property
    def dv_mps(self) -> numpy.ndarray[typing.Any, numpy.dtype[numpy.float64]]:
        """
        shape + (3,): optimal impulses [m/s], CW frame
        """
    @property
    def dv_norm_mps(self) -> numpy.ndarray[typing.Any, numpy.dtype[numpy.float64]]:
        """
        |dv| [m/s]
        """
    @property
    def exit_axis(self) -> numpy.ndarray[typing.Any, numpy.dtype[numpy.int32]]:
        """
        face reached: 0 radial, 1 intrack, 2 crosstrack
        """
    @property
    def t_before_tca_s(self) -> numpy.ndarray[typing.Any, numpy.dtype[numpy.float64]]:
        """
        burn times [s before TCA]
        """
class BoxExitWindowOptimum:
    """
    Best burn time in a window and its manoeuvre.
    """
    def __repr__(self) -> str:
        ...
    @property
    def manoeuvre(self) -> BoxExitManoeuvre:
        ...
    @property
    def t_before_tca_s(self) -> float:
        """
        [s before TCA]
        """
class ImpulsiveProblem:
    """
    One impulse in `window` [s before TCA], each component bounded by dv_max_mps [m/s].
    """
    window: BurnWindow
    def __init__(self, window: BurnWindow, dv_max_mps: float = 100.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def validate(self) -> None:
        ...
    @property
    def dv_max_mps(self) -> float:
        """
        [m/s]
        """
    @dv_max_mps.setter
    def dv_max_mps(self, arg0: float) -> None:
        ...
class Nc2dResult:
    """
    Curvilinear 2-D collision expectation (Hall, Baars & Casali 2023).
    """
    def __repr__(self) -> str:
        ...
    @property
    def converged(self) -> bool:
        ...
    @property
    def frame_rotated(self) -> bool:
        ...
    @property
    def linearisations(self) -> int:
        ...
    @property
    def nc(self) -> float:
        ...
    @property
    def q_min(self) -> float:
        ...
    @property
    def sigma_t_s(self) -> float:
        """
        sqrt(2 / Q'') [s]
        """
    @property
    def sphere_evaluations(self) -> int:
        ...
    @property
    def status(self) -> str:
        ...
    @property
    def t_min_s(self) -> float:
        """
        time of the minimum of Q [s from TCA]
        """
class Nc3dResult:
    """
    3-D collision expectation (Hall 2021).
    """
    def __repr__(self) -> str:
        ...
    @property
    def converged(self) -> bool:
        ...
    @property
    def nc(self) -> float:
        ...
    @property
    def rate_evaluations(self) -> int:
        ...
    @property
    def status(self) -> str:
        ...
    @property
    def t_begin_s(self) -> float:
        """
        integration window [s from TCA]
        """
    @property
    def t_end_s(self) -> float:
        ...
    @property
    def t_peak_s(self) -> float:
        ...
    @property
    def window_limited(self) -> bool:
        ...
class NloptOptions:
    """
    Multistart and tolerance settings of solve_nlopt.
    """
    burn_time_starts_per_period: int
    constraint_tolerance: float
    ftol_rel: float
    kkt_tolerance: float
    max_burn_time_starts: int
    max_evaluations_per_start: int
    restarts: int
    seed: int
    starts_per_branch: int
    starts_per_burn_time: int
    xtol_rel: float
    def __init__(self) -> None:
        ...
    def validate(self) -> None:
        ...
class PlanStatus:
    """
    Every planner's outcome. ok: certified; not_needed: the requirement already holds (dv 0); uncertified: feasible but a check failed; failed: no burn; blackout: the burn time is in a blackout window. str() is the CSV spelling.
    
    Members:
    
      ok
    
      not_needed
    
      uncertified
    
      failed
    
      blackout
    """
    __members__: typing.ClassVar[dict[str, PlanStatus]]
    blackout: typing.ClassVar[PlanStatus]
    failed: typing.ClassVar[PlanStatus]
    not_needed: typing.ClassVar[PlanStatus]
    ok: typing.ClassVar[PlanStatus]
    uncertified: typing.ClassVar[PlanStatus]
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: int) -> None:
        ...
    def __int__(self) -> int:
        ...
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: int) -> None:
        ...
    @typing.overload
    def __str__(self) -> str:
        ...
    @typing.overload
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class NloptCrossCheck:
    """
    A planner's burn checked by an NLopt solve at its time.
    """
    def __repr__(self) -> str:
        ...
    @property
    def nlopt(self) -> NloptResult:
        """
        the solve; a status other than failed carries a finite |dv|
        """
    @property
    def rel_gap(self) -> float:
        """
        |dv_nlopt| / |dv_burn| - 1 (< 0: NLopt found a cheaper burn); NaN when NLopt failed or the burn has no impulse
        """
class NloptResult:
    """
    Outcome of solve_nlopt.
    """
    def __repr__(self) -> str:
        ...
    def proven_unreachable(self) -> bool:
        """
        True when no branch can be reached within dv_max (decided exactly, fixed burn time, affine branches).
        """
    @property
    def branch(self) -> int:
        """
        criterion branch the best point satisfies
        """
    @property
    def dv_mps(self) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        """
        (3,) best impulse [m/s], model frame; NaN when failed
        """
    @property
    def dv_norm_mps(self) -> float:
        """
        [m/s]; NaN when failed
        """
    @property
    def evaluations(self) -> int:
        ...
    @property
    def failed_starts(self) -> int:
        ...
    @property
    def message(self) -> str:
        ...
    @property
    def starts(self) -> int:
        ...
    @property
    def status(self) -> PlanStatus:
        ...
    @property
    def t_before_tca_s(self) -> float:
        """
        burn time of the best point [s before TCA]
        """
    @property
    def unreachable_branches(self) -> int:
        ...
class Thruster:
    """
    A row of the memo's Table 2: specific impulse range [s].
    """
    label: str
    name: str
    def __init__(self, name: str, label: str, isp_min_s: float, isp_max_s: float) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def exhaust_velocity_max_mps(self) -> float:
        """
        [m/s], memo g0 = 9.81
        """
    def exhaust_velocity_min_mps(self) -> float:
        """
        [m/s], memo g0 = 9.81
        """
    @property
    def isp_max_s(self) -> float:
        """
        [s]
        """
    @isp_max_s.setter
    def isp_max_s(self, arg0: float) -> None:
        ...
    @property
    def isp_min_s(self) -> float:
        """
        [s]
        """
    @isp_min_s.setter
    def isp_min_s(self, arg0: float) -> None:
        ...
class RegimePreset:
    """
    One of the memo's regimes (Section 4, Table 1).
    """
    def __repr__(self) -> str:
        ...
    def orbit(self) -> CircularOrbit:
        """
        Circular orbit with the memo's mu and the WGS-84 radius.
        """
    @property
    def altitude_m(self) -> float:
        """
        [m]
        """
    @property
    def box(self) -> ProximityBox:
        ...
    @property
    def name(self) -> str:
        ...
class SweepMethod:
    """
    closed form only, or with an NLopt solve at every point.
    
    Members:
    
      closed
    
      nlopt
    
      both
    """
    __members__: typing.ClassVar[dict[str, SweepMethod]]
    both: typing.ClassVar[SweepMethod]
    closed: typing.ClassVar[SweepMethod]
    nlopt: typing.ClassVar[SweepMethod]
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: int) -> None:
        ...
    def __int__(self) -> int:
        ...
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: int) -> None:
        ...
    @typing.overload
    def __str__(self) -> str:
        ...
    @typing.overload
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class SweepCase:
    """
    One orbit and box to sweep.
    """
    box: ProximityBox
    orbit: CircularOrbit
    regime: str
    def __init__(self, regime: str, orbit: CircularOrbit, box: ProximityBox) -> None:
        ...
    def validate(self) -> None:
        ...
class SweepSettings:
    """
    Burn times from window.t_max_before_tca_s down to t_min in steps of step_s [s].
    """
    method: SweepMethod
    nlopt: NloptOptions
    window: BurnWindow
    def __init__(self) -> None:
        ...
    def burn_times_s(self) -> numpy.ndarray[typing.Any, numpy.dtype[numpy.float64]]:
        ...
    def point_count(self) -> int:
        ...
    def validate(self) -> None:
        ...
    @property
    def dv_max_mps(self) -> float:
        """
        [m/s]
        """
    @dv_max_mps.setter
    def dv_max_mps(self, arg0: float) -> None:
        ...
    @property
    def mass_kg(self) -> float:
        """
        spacecraft mass before the burn [kg]
        """
    @mass_kg.setter
    def mass_kg(self, arg0: float) -> None:
        ...
    @property
    def step_s(self) -> float:
        """
        [s]
        """
    @step_s.setter
    def step_s(self, arg0: float) -> None:
        ...
    @property
    def thruster(self) -> Thruster | None:
        """
        Thruster or None: propellant at its maximum I_sp
        """
    @thruster.setter
    def thruster(self, arg0: Thruster | None) -> None:
        ...
class ChargedPair:
    """
    Masses of the two craft [kg] and the Coulomb constant [N m^2/C^2].
    """
    m1_kg: float
    m2_kg: float
    def __init__(self, m1_kg: float, m2_kg: float, coulomb_constant: float = 8990000000.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def charge_product_from_mu(self, mu_m3ps2: float) -> float:
        """
        Inverse of Eq. (6): Q [C^2] for mu [m^3/s^2].
        """
    def mu_from_charge_product(self, q_c2: float) -> float:
        """
        Eq. (6): mu [m^3/s^2] for the charge product Q [C^2].
        """
    def mu_per_charge_product(self) -> float:
        """
        k_c (1/m1 + 1/m2) [m^3/s^2 per C^2].
        """
    def validate(self) -> None:
        ...
    @property
    def coulomb_constant(self) -> float:
        """
        [N m^2/C^2]
        """
    @coulomb_constant.setter
    def coulomb_constant(self, arg0: float) -> None:
        ...
class TwoCraftState:
    """
    Inertial states of both craft [m, m/s].
    """
    r1_m: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]
    r2_m: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]
    v1_mps: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]
    v2_mps: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]
    def __init__(self, r1_m: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]], v1_mps: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]], r2_m: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]], v2_mps: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def relative(self) -> KeplerState:
        """
        State of craft 2 relative to craft 1.
        """
class ScheduleBranch:
    """
    Where the Phase II symmetry point D lies.
    
    Members:
    
      periapsis
    
      apoapsis
    
      circular
    """
    __members__: typing.ClassVar[dict[str, ScheduleBranch]]
    apoapsis: typing.ClassVar[ScheduleBranch]
    circular: typing.ClassVar[ScheduleBranch]
    periapsis: typing.ClassVar[ScheduleBranch]
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: int) -> None:
        ...
    def __int__(self) -> int:
        ...
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: int) -> None:
        ...
    @typing.overload
    def __str__(self) -> str:
        ...
    @typing.overload
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class ScheduleRequest:
    """
    Trigger separation r_o [m], safety distance r_s [m] and factor gamma (closest approach gamma r_s), Phase I mu_I < 0 [m^3/s^2], branch, t_B search tolerance.
    """
    branch: ScheduleBranch
    gamma: float
    mu_I_m3ps2: float
    r_o_m: float
    r_s_m: float
    relative_tolerance: float
    def __init__(self, r_o_m: float = 15.0, r_s_m: float = 7.0, gamma: float = 1.0, mu_I_m3ps2: float = -0.01, branch: ScheduleBranch = ..., relative_tolerance: float = 1e-11) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def validate(self) -> None:
        ...
class ChargeSchedule:
    """
    A planned three-phase schedule. Times [s] (Phase I starts at A), mu [m^3/s^2], charge products Q [C^2] (1 uC^2 = 1e-12 C^2), radii [m], angles [rad].
    """
    def J1_c2(self) -> float:
        """
        Eq. (66) peak charge product max |Q| [C^2].
        """
    def J2_c2(self) -> float:
        """
        Eq. (66) time-averaged |Q| over A to E [C^2].
        """
    def __repr__(self) -> str:
        ...
    @property
    def Q_III_c2(self) -> float:
        ...
    @property
    def Q_II_c2(self) -> float:
        ...
    @property
    def Q_I_c2(self) -> float:
        ...
    @property
    def angle_AOD_rad(self) -> float:
        ...
    @property
    def angle_BOD_rad(self) -> float:
        ...
    @property
    def at_A(self) -> KeplerState:
        ...
    @property
    def at_B(self) -> KeplerState:
        ...
    @property
    def at_C(self) -> KeplerState:
        ...
    @property
    def at_E(self) -> KeplerState:
        ...
    @property
    def branch(self) -> ScheduleBranch:
        ...
    @property
    def exit_direction_error_rad(self) -> float:
        ...
    @property
    def exit_radius_error_m(self) -> float:
        ...
    @property
    def iterations(self) -> int:
        ...
    @property
    def mu_III_m3ps2(self) -> float:
        ...
    @property
    def mu_II_m3ps2(self) -> float:
        ...
    @property
    def mu_I_m3ps2(self) -> float:
        ...
    @property
    def r_D_m(self) -> float:
        ...
    @property
    def r_min_ideal_m(self) -> float:
        ...
    @property
    def residual_m(self) -> float:
        ...
    @property
    def t_A_s(self) -> float:
        """
        free drift from the initial state to A [s]
        """
    @property
    def t_B_s(self) -> float:
        ...
    @property
    def t_III_s(self) -> float:
        ...
    @property
    def t_II_s(self) -> float:
        ...
    @property
    def t_periapsis_I_s(self) -> float:
        ...
class TriggerPoint:
    """
    Free-drift geometry: time to A [s], state at A, impact parameter [m].
    """
    def __repr__(self) -> str:
        ...
    @property
    def at_A(self) -> KeplerState:
        ...
    @property
    def impact_parameter_m(self) -> float:
        ...
    @property
    def t_A_s(self) -> float:
        ...
class ChargeCost:
    """
    j1: peak charge product; j2: time-averaged charge product (Eq. 66).
    
    Members:
    
      j1
    
      j2
    """
    __members__: typing.ClassVar[dict[str, ChargeCost]]
    j1: typing.ClassVar[ChargeCost]
    j2: typing.ClassVar[ChargeCost]
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: int) -> None:
        ...
    def __int__(self) -> int:
        ...
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: int) -> None:
        ...
    @typing.overload
    def __str__(self) -> str:
        ...
    @typing.overload
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class MuIOptimum:
    """
    The schedule at the cost-minimising mu_I.
    """
    def __repr__(self) -> str:
        ...
    @property
    def cost_c2(self) -> float:
        """
        J1 or J2 at the optimum [C^2]
        """
    @property
    def evaluations(self) -> int:
        ...
    @property
    def on_lower_edge(self) -> bool:
        ...
    @property
    def on_upper_edge(self) -> bool:
        ...
    @property
    def schedule(self) -> ChargeSchedule:
        ...
class FlightIntegrator:
    """
    quadrature (default, exact) or cvode (independent check).
    
    Members:
    
      quadrature
    
      cvode
    """
    __members__: typing.ClassVar[dict[str, FlightIntegrator]]
    cvode: typing.ClassVar[FlightIntegrator]
    quadrature: typing.ClassVar[FlightIntegrator]
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: int) -> None:
        ...
    def __int__(self) -> int:
        ...
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: int) -> None:
        ...
    @typing.overload
    def __str__(self) -> str:
        ...
    @typing.overload
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class CvodeOptions:
    """
    CVODE (Adams) tolerances: relative, absolute [m, m/s].
    """
    absolute_tolerance: float
    fixed_point_acceleration: int
    max_steps: int
    relative_tolerance: float
    def __init__(self, relative_tolerance: float = 1e-12, absolute_tolerance: float = 1e-12, max_steps: int = 1000000, fixed_point_acceleration: int = 0) -> None:
        ...
class Formulation:
    """
    encke: deviation from each phase's conic; cowell: direct.
    
    Members:
    
      encke
    
      cowell
    """
    __members__: typing.ClassVar[dict[str, Formulation]]
    cowell: typing.ClassVar[Formulation]
    encke: typing.ClassVar[Formulation]
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: int) -> None:
        ...
    def __int__(self) -> int:
        ...
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: int) -> None:
        ...
    @typing.overload
    def __str__(self) -> str:
        ...
    @typing.overload
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class TrajectorySample:
    @property
    def phase(self) -> int:
        ...
    @property
    def relative(self) -> KeplerState:
        ...
    @property
    def t_from_A_s(self) -> float:
        ...
class SimulationOptions:
    """
    How simulate_schedule integrates (CVODE).
    """
    cvode: CvodeOptions
    formulation: Formulation
    def __init__(self) -> None:
        ...
    @property
    def on_sample(self) -> typing.Callable[[TrajectorySample], None]:
        """
        callable(TrajectorySample) or None
        """
    @on_sample.setter
    def on_sample(self, arg0: typing.Callable[[TrajectorySample], None]) -> None:
        ...
    @property
    def sample_interval_s(self) -> float:
        """
        > 0: sample every this [s]
        """
    @sample_interval_s.setter
    def sample_interval_s(self, arg0: float) -> None:
        ...
class SimulationResult:
    """
    CVODE flight of a schedule from A to E.
    """
    def __repr__(self) -> str:
        ...
    @property
    def at_E(self) -> KeplerState:
        ...
    @property
    def exit_angle_deg(self) -> float:
        """
        [deg]
        """
    @property
    def exit_speed_change_mps(self) -> float:
        """
        [m/s]
        """
    @property
    def r_min_m(self) -> float:
        """
        closest approach [m]
        """
    @property
    def steps(self) -> int:
        ...
    @property
    def t_r_min_from_A_s(self) -> float:
        """
        [s]
        """
class CompensationOptions:
    """
    Shooting settings of compensate_debye.
    """
    jacobian_step: float
    max_iterations: int
    simulation: SimulationOptions
    tolerance: float
    def __init__(self) -> None:
        ...
    @property
    def integrator(self) -> FlightIntegrator:
        """
        quadrature (default) or cvode
        """
    @integrator.setter
    def integrator(self, arg0: FlightIntegrator) -> None:
        ...
class CompensatedSchedule:
    """
    A schedule re-targeted for Debye shielding.
    """
    def __repr__(self) -> str:
        ...
    @property
    def check(self) -> SimulationResult:
        """
        CVODE flight of the compensated schedule
        """
    @property
    def converged(self) -> bool:
        ...
    @property
    def extra_J1_c2(self) -> float:
        """
        [C^2]
        """
    @property
    def extra_J2_c2(self) -> float:
        """
        [C^2]
        """
    @property
    def force_vanishes(self) -> bool:
        """
        the shielding screens the force at gamma r_s: no schedule can be compensated
        """
    @property
    def iterations(self) -> int:
        ...
    @property
    def message(self) -> str:
        ...
    @property
    def residual(self) -> float:
        ...
    @property
    def schedule(self) -> ChargeSchedule:
        ...
class SweepPointStatus:
    """
    Whether a sweep point has a schedule.
    
    Members:
    
      ok
    
      no_solution
    """
    __members__: typing.ClassVar[dict[str, SweepPointStatus]]
    no_solution: typing.ClassVar[SweepPointStatus]
    ok: typing.ClassVar[SweepPointStatus]
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: int) -> None:
        ...
    def __int__(self) -> int:
        ...
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: int) -> None:
        ...
    @typing.overload
    def __str__(self) -> str:
        ...
    @typing.overload
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class ImpactParameterPoint:
    """
    A Fig. 8 sweep point (charge products [C^2]).
    """
    def __repr__(self) -> str:
        ...
    @property
    def Q_II_c2(self) -> float:
        """
        NaN when status is no_solution
        """
    @property
    def Q_I_c2(self) -> float:
        """
        NaN when status is no_solution
        """
    @property
    def circular(self) -> bool:
        ...
    @property
    def d_m(self) -> float:
        ...
    @property
    def q_multiple(self) -> float:
        """
        k of Q_I = k Q_I,c (1 for the circular row)
        """
    @property
    def reason(self) -> str:
        """
        the no_solution message, empty when ok
        """
    @property
    def status(self) -> SweepPointStatus:
        ...
class MuIPoint:
    """
    A Fig. 10 sweep point.
    """
    def __repr__(self) -> str:
        ...
    @property
    def mu_I_abs_m3ps2(self) -> float:
        ...
    @property
    def reason(self) -> str:
        ...
    @property
    def schedule(self) -> ChargeSchedule:
        """
        meaningful only when status is ok
        """
    @property
    def status(self) -> SweepPointStatus:
        ...
class QuadratureTolerance:
    """
    Adaptive Gauss-Kronrod acceptance.
    """
    absolute: float
    max_subintervals: int
    relative: float
    def __init__(self, relative: float = 1e-13, absolute: float = 0.0, max_subintervals: int = 64) -> None:
        ...
    def validate(self) -> None:
        ...
class ShieldedFlightOptions:
    """
    Settings of the quadrature flight.
    """
    near_circular_cvode: CvodeOptions
    near_circular_eccentricity: float
    quadrature: QuadratureTolerance
    def __init__(self) -> None:
        ...
    def validate(self) -> None:
        ...
class PhaseMethod:
    """
    How a constant-charge phase was flown.
    
    Members:
    
      quadrature
    
      cvode_near_circular
    
      conic_near_circular
    """
    __members__: typing.ClassVar[dict[str, PhaseMethod]]
    conic_near_circular: typing.ClassVar[PhaseMethod]
    cvode_near_circular: typing.ClassVar[PhaseMethod]
    quadrature: typing.ClassVar[PhaseMethod]
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: int) -> None:
        ...
    def __int__(self) -> int:
        ...
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: int) -> None:
        ...
    @typing.overload
    def __str__(self) -> str:
        ...
    @typing.overload
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class ShieldedPhase:
    """
    One constant-charge phase flown for a duration.
    """
    def __repr__(self) -> str:
        ...
    @property
    def apoapsis_m(self) -> float:
        """
        inf for an unbound phase
        """
    @property
    def at_end(self) -> KeplerState:
        ...
    @property
    def energy_m2ps2(self) -> float:
        ...
    @property
    def evaluations(self) -> int:
        ...
    @property
    def h_m2ps(self) -> float:
        ...
    @property
    def method(self) -> PhaseMethod:
        ...
    @property
    def periapsis_m(self) -> float:
        ...
    @property
    def r_min_m(self) -> float:
        ...
    @property
    def t_r_min_s(self) -> float:
        """
        from the phase start [s]
        """
class ShieldedFlight:
    """
    A three-phase schedule flown by quadrature from A.
    """
    def __repr__(self) -> str:
        ...
    @property
    def at_B(self) -> KeplerState:
        ...
    @property
    def at_C(self) -> KeplerState:
        ...
    @property
    def at_E(self) -> KeplerState:
        ...
    @property
    def exit_angle_deg(self) -> float:
        ...
    @property
    def exit_speed_change_mps(self) -> float:
        ...
    @property
    def phases(self) -> list[ShieldedPhase]:
        """
        [Phase I, II, III]
        """
    @property
    def r_min_m(self) -> float:
        ...
    @property
    def t_r_min_from_A_s(self) -> float:
        ...
class DebyeSweepGrid:
    """
    Debye lengths from from_m to to_m [m], even or log spacing.
    """
    from_m: float
    log_spacing: bool
    points: int
    to_m: float
    def __init__(self, from_m: float = 10.0, to_m: float = 1000.0, points: int = 200, log_spacing: bool = False) -> None:
        ...
    def at(self, k: int) -> float:
        ...
    def validate(self) -> None:
        ...
class DebyeSweepOptions:
    compensate: bool
    integrator: FlightIntegrator
    def __init__(self, integrator: FlightIntegrator = ..., compensate: bool = False) -> None:
        ...
class RobustDebyeRequest:
    """
    Debye-length range [from_m, to_m] [m] (to_m may be inf).
    """
    from_m: float
    grid_points: int
    integrator: FlightIntegrator
    max_design_ratio: float
    to_m: float
    def __init__(self, from_m: float = 30.0, to_m: float = ..., grid_points: int = 24, max_design_ratio: float = 100.0, integrator: FlightIntegrator = ...) -> None:
        ...
    def validate(self) -> None:
        ...
class WorstDebye:
    """
    The smallest closest approach over a Debye-length range.
    """
    def __repr__(self) -> str:
        ...
    @property
    def debye_m(self) -> float:
        """
        inf when the unshielded case is the worst
        """
    @property
    def flights(self) -> int:
        ...
    @property
    def r_min_m(self) -> float:
        ...
class RobustSchedule:
    """
    A schedule keeping r_min >= gamma r_s over a Debye range.
    """
    def __repr__(self) -> str:
        ...
    @property
    def check_at_worst(self) -> SimulationResult:
        ...
    @property
    def design_debye_m(self) -> float:
        ...
    @property
    def extra_J1_c2(self) -> float:
        ...
    @property
    def extra_J2_c2(self) -> float:
        ...
    @property
    def schedule(self) -> ChargeSchedule:
        ...
    @property
    def worst(self) -> WorstDebye:
        ...
class CdmEntry:
    """
    A KEY = value [unit] line kept but not interpreted.
    """
    __hash__: typing.ClassVar[None] = None
    key: str
    def __eq__(self, arg0: CdmEntry) -> bool:
        ...
    def __init__(self, key: str, value: str, unit: str = '') -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def line(self) -> int:
        """
        source line (0 if built in code)
        """
    @line.setter
    def line(self, arg0: int) -> None:
        ...
    @property
    def unit(self) -> str:
        """
        as written between brackets, '' if none
        """
    @unit.setter
    def unit(self, arg0: str) -> None:
        ...
    @property
    def value(self) -> str:
        """
        as written
        """
    @value.setter
    def value(self, arg0: str) -> None:
        ...
class CdmBlock:
    """
    A block's COMMENT lines and its uninterpreted keywords, in order.
    """
    __hash__: typing.ClassVar[None] = None
    comments: list[str]
    entries: list[CdmEntry]
    def __eq__(self, arg0: CdmBlock) -> bool:
        ...
    def __init__(self) -> None:
        ...
    def find(self, key: str) -> CdmEntry | None:
        """
        The entry with this key (a copy), or None.
        """
class CdmObject:
    """
    One object's segment of a CDM, in the message's units ([km], [km/s]).
    """
    __hash__: typing.ClassVar[None] = None
    additional_parameters: CdmBlock
    catalog_name: str
    covariance_block: CdmBlock
    covariance_extra: CdmBlock
    covariance_method: str
    ephemeris_name: str
    has_drag_row: bool
    has_srp_row: bool
    has_thrust_row: bool
    international_designator: str
    maneuverable: str
    metadata: CdmBlock
    object_designator: str
    object_name: str
    od_parameters: CdmBlock
    ref_frame: str
    state_vector: CdmBlock
    def __eq__(self, arg0: CdmObject) -> bool:
        ...
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def covariance_rtn_6x6(self) -> numpy.ndarray[tuple[typing.Literal[6], typing.Literal[6]], numpy.dtype[numpy.float64]]:
        """
        (6, 6) position-velocity block
        """
    @property
    def covariance(self) -> numpy.ndarray[tuple[typing.Literal[9], typing.Literal[9]], numpy.dtype[numpy.float64]]:
        """
        (9, 9) symmetric RTN covariance [m**2, m**2/s, ...]
        """
    @covariance.setter
    def covariance(self, arg0: numpy.ndarray[tuple[typing.Literal[9], typing.Literal[9]], numpy.dtype[numpy.float64]]) -> None:
        ...
    @property
    def hbr_m(self) -> float | None:
        """
        CDM 2.0 HBR [m] or None
        """
    @hbr_m.setter
    def hbr_m(self, arg0: float | None) -> None:
        ...
    @property
    def object(self) -> str:
        """
        'OBJECT1' or 'OBJECT2'
        """
    @object.setter
    def object(self, arg0: str) -> None:
        ...
    @property
    def position_km(self) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        """
        (3,) [km] in REF_FRAME
        """
    @position_km.setter
    def position_km(self, arg0: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]) -> None:
        ...
    @property
    def velocity_kmps(self) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        """
        (3,) [km/s] in REF_FRAME
        """
    @velocity_kmps.setter
    def velocity_kmps(self, arg0: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]) -> None:
        ...
class Cdm:
    """
    One Conjunction Data Message as written (CCSDS 508.0-B-1 / 2.0 draft), message units.
    """
    __hash__: typing.ClassVar[None] = None
    collision_probability: float | None
    collision_probability_method: str
    creation_date: str
    header: CdmBlock
    message_for: str
    message_id: str
    object1: CdmObject
    object2: CdmObject
    originator: str
    relative: CdmBlock
    source: str
    tca_line: int
    version: str
    warnings: list[str]
    def __eq__(self, arg0: Cdm) -> bool:
        ...
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def hbr_comment_m(self) -> float | None:
        """
        combined HBR [m] from a COMMENT HBR line, or None
        """
    @hbr_comment_m.setter
    def hbr_comment_m(self, arg0: float | None) -> None:
        ...
    @property
    def miss_distance_m(self) -> float | None:
        """
        [m] or None
        """
    @miss_distance_m.setter
    def miss_distance_m(self, arg0: float | None) -> None:
        ...
    @property
    def relative_position_rtn_m(self) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]] | None:
        """
        (3,) [m] or None
        """
    @relative_position_rtn_m.setter
    def relative_position_rtn_m(self, arg0: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]] | None) -> None:
        ...
    @property
    def relative_speed_mps(self) -> float | None:
        """
        [m/s] or None
        """
    @relative_speed_mps.setter
    def relative_speed_mps(self, arg0: float | None) -> None:
        ...
    @property
    def relative_velocity_rtn_mps(self) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]] | None:
        """
        (3,) [m/s] or None
        """
    @relative_velocity_rtn_mps.setter
    def relative_velocity_rtn_mps(self, arg0: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]] | None) -> None:
        ...
    @property
    def tca(self) -> str:
        """
        TCA as written (UTC)
        """
    @tca.setter
    def tca(self, arg0: str) -> None:
        ...
class EncounterGeometry:
    """
    Short-term encounter frame at TCA: relative state (object 1 - object 2), combined covariance, encounter plane, miss vector and its 2x2 covariance.
    """
    def __repr__(self) -> str:
        ...
    @property
    def combined_covariance_m2(self) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[3]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def covariance_m2(self) -> numpy.ndarray[tuple[typing.Literal[2], typing.Literal[2]], numpy.dtype[numpy.float64]]:
        """
        (2, 2) [m^2]
        """
    @property
    def miss_distance_m(self) -> float:
        ...
    @property
    def miss_m(self) -> numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        """
        (2,) [m]
        """
    @property
    def plane_axes(self) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[2]], numpy.dtype[numpy.float64]]:
        """
        (3, 2) inertial unit vectors of the plane
        """
    @property
    def relative_position_m(self) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def relative_speed_mps(self) -> float:
        ...
    @property
    def relative_velocity_mps(self) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
class HardBodyRadius:
    """
    The combined HBR [m] a Pc uses and where it came from.
    """
    def __repr__(self) -> str:
        ...
    @property
    def hbr_m(self) -> float:
        ...
    @property
    def source(self) -> str:
        """
        'user', 'cdm' or 'comment'
        """
    @property
    def warnings(self) -> list[str]:
        ...
class Pc2dOptions:
    """
    Accuracy of pc_2d.
    """
    max_intervals: int
    relative_tolerance: float
    def __init__(self) -> None:
        ...
    @property
    def clip_factor(self) -> float:
        """
        CARA's eigenvalue clipping factor
        """
    @clip_factor.setter
    def clip_factor(self, arg0: float) -> None:
        ...
    @property
    def max_trapezoid_nodes(self) -> int:
        """
        nodes before Gauss-Kronrod takes over from the periodic trapezoid rule (0: Gauss-Kronrod only)
        """
    @max_trapezoid_nodes.setter
    def max_trapezoid_nodes(self, arg0: int) -> None:
        ...
class Pc2dResult:
    """
    2-D probability of collision.
    """
    def __repr__(self) -> str:
        ...
    @property
    def converged(self) -> bool:
        ...
    @property
    def covariance_remediated(self) -> bool:
        ...
    @property
    def evaluations(self) -> int:
        ...
    @property
    def grad_log_pc(self) -> numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        """
        (2,) d ln Pc / d miss [1/m]
        """
    @property
    def log_pc(self) -> float:
        """
        ln Pc, accurate where pc underflows
        """
    @property
    def pc(self) -> float:
        ...
    @property
    def periodic_trapezoid(self) -> bool:
        """
        True when the periodic trapezoid rule settled; False when Gauss-Kronrod was used
        """
    @property
    def relative_error_estimate(self) -> float:
        ...
class Pc2dKernel:
    """
    pc_2d precomputed for one covariance and HBR, many miss vectors.
    """
    def __call__(self, miss_m: numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]]) -> Pc2dResult:
        ...
    def __init__(self, covariance_m2: numpy.ndarray[tuple[typing.Literal[2], typing.Literal[2]], numpy.dtype[numpy.float64]], hbr_m: float, options: Pc2dOptions = ...) -> None:
        ...
    def axes(self) -> numpy.ndarray[tuple[typing.Literal[2], typing.Literal[2]], numpy.dtype[numpy.float64]]:
        ...
    def covariance_m2(self) -> numpy.ndarray[tuple[typing.Literal[2], typing.Literal[2]], numpy.dtype[numpy.float64]]:
        ...
    def covariance_remediated(self) -> bool:
        ...
    def hbr_m(self) -> float:
        ...
    def pc(self, miss_m: numpy.ndarray[typing.Any, numpy.dtype[numpy.float64]]) -> tuple:
        """
        (pc, log_pc) arrays for miss vectors of shape (..., 2) [m], in one call.
        """
    def sigma_m(self) -> numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
class MissConvention:
    """
    projected: the relative position projected on the encounter plane (reproduces CARA's Pc2D); cara_pc_circle: |r| along its in-plane direction (CARA's Pc2D_NoAdj).
    
    Members:
    
      projected
    
      cara_pc_circle
    """
    __members__: typing.ClassVar[dict[str, MissConvention]]
    cara_pc_circle: typing.ClassVar[MissConvention]
    projected: typing.ClassVar[MissConvention]
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: int) -> None:
        ...
    def __int__(self) -> int:
        ...
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: int) -> None:
        ...
    @typing.overload
    def __str__(self) -> str:
        ...
    @typing.overload
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class ConjunctionPc:
    """
    A conjunction's 2-D Pc with its geometry.
    """
    def __repr__(self) -> str:
        ...
    @property
    def geometry(self) -> EncounterGeometry:
        ...
    @property
    def hbr_m(self) -> float:
        ...
    @property
    def miss_used_m(self) -> numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        """
        (2,) miss vector integrated over [m]
        """
    @property
    def pc(self) -> Pc2dResult:
        ...
class AvoidanceRequirement:
    """
    When a conjunction counts as avoided: Pc <= max_pc, or miss >= min_miss_m.
    """
    class Kind:
        """
        Members:
        
          max_pc
        
          min_miss
        """
        __members__: typing.ClassVar[dict[str, AvoidanceRequirement.Kind]]
        max_pc: typing.ClassVar[AvoidanceRequirement.Kind]
        min_miss: typing.ClassVar[AvoidanceRequirement.Kind]
        def __eq__(self, other: typing.Any) -> bool:
            ...
        def __getstate__(self) -> int:
            ...
        def __hash__(self) -> int:
            ...
        def __index__(self) -> int:
            ...
        def __init__(self, value: int) -> None:
            ...
        def __int__(self) -> int:
            ...
        def __ne__(self, other: typing.Any) -> bool:
            ...
        def __repr__(self) -> str:
            ...
        def __setstate__(self, state: int) -> None:
            ...
        @typing.overload
        def __str__(self) -> str:
            ...
        @typing.overload
        def __str__(self) -> str:
            ...
        @property
        def name(self) -> str:
            ...
        @property
        def value(self) -> int:
            ...
    kind: AvoidanceRequirement.Kind
    max_pc: float
    min_miss_m: float
    @staticmethod
    def miss_at_least(min_miss_m: float) -> AvoidanceRequirement:
        ...
    @staticmethod
    def pc_at_most(max_pc: float) -> AvoidanceRequirement:
        ...
    def __repr__(self) -> str:
        ...
    def validate(self) -> None:
        ...
class AvoidanceProblem:
    """
    One conjunction's linearised avoidance problem for a burn of object 1 or 2.
    """
    @typing.overload
    def __init__(self, conjunction: Conjunction, hbr_m: float, requirement: AvoidanceRequirement, manoeuvring_object: int, pc_options: Pc2dOptions = ...) -> None:
        ...
    @typing.overload
    def __init__(self, conjunction: Conjunction, hbr_m: float, requirement: AvoidanceRequirement, manoeuvring_object: int, model: LinearTransitionModel, pc_options: Pc2dOptions = ...) -> None:
        """
        The same with your own LinearTransitionModel (e.g. a Python subclass) of the manoeuvring object.
        """
    def burn_needed(self) -> bool:
        ...
    def geometry(self) -> EncounterGeometry:
        ...
    def manoeuvring_object(self) -> int:
        ...
    def miss_before_m(self) -> numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    def miss_from_impulse(self, t_before_tca_s: float) -> numpy.ndarray[tuple[typing.Literal[2], typing.Literal[3]], numpy.dtype[numpy.float64]]:
        """
        (2, 3) A(t) = P Phi_rv(t): miss change [m] per burn [m/s]
        """
    def model(self) -> LinearTransitionModel:
        ...
    def pc(self, miss_m: numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]]) -> Pc2dResult:
        ...
    def plane_from_tca_rtn(self) -> numpy.ndarray[tuple[typing.Literal[2], typing.Literal[3]], numpy.dtype[numpy.float64]]:
        """
        (2, 3) P: miss change [m] per displacement [m] at TCA on the RTN axes at TCA
        """
    def reference_orbit(self) -> CircularOrbit:
        ...
    def relative_velocity_from_impulse(self, t_before_tca_s: float) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[3]], numpy.dtype[numpy.float64]]:
        """
        (3, 3) relative velocity change at TCA (object 1 - object 2, inertial) [m/s] per burn [m/s]
        """
    def requirement(self) -> AvoidanceRequirement:
        ...
    def violation(self, miss_m: numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]]) -> tuple:
        """
        (v, dv/dm): ln(Pc/max_pc) or ln(min_miss/|m|); avoided when v <= 0.
        """
class Burn:
    """
    The fields every planner's plan has (AvoidanceBurn, MultiAvoidanceBurn, ... derive from it); construct one to cross-check or return from a burn planned elsewhere.
    """
    def __init__(self, status: PlanStatus, t_before_tca_s: typing.SupportsFloat | typing.SupportsIndex, dv_rtn_mps: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], message: str = '') -> None:
        ...
    def usable(self) -> bool:
        """
        True for ok or not_needed (dv = 0).
        """
    @property
    def dv_norm_mps(self) -> float:
        """
        |dv| [m/s]
        """
    @property
    def dv_rtn_mps(self) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        """
        (3,) [m/s], manoeuvring object's RTN at the burn
        """
    @property
    def message(self) -> str:
        """
        why, when status is not ok; otherwise what the planner certified
        """
    @property
    def status(self) -> PlanStatus:
        ...
    @property
    def t_before_tca_s(self) -> float:
        """
        [s before TCA] (several conjunctions: before the earliest TCA)
        """
class AvoidanceBurn(Burn):
    """
    A burn for one conjunction (Burn's fields, and what it does).
    """
    def __repr__(self) -> str:
        ...
    @property
    def log_pc_after(self) -> float:
        ...
    @property
    def miss_after_m(self) -> numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        """
        (2,) [m]
        """
    @property
    def pc_after(self) -> float:
        ...
    @property
    def violation_after(self) -> float:
        ...
class ExactAvoidanceOptions:
    certificate_gap: float
    kkt_tolerance: float
    max_splits: int
    def __init__(self) -> None:
        ...
class ExactAvoidancePlanner:
    """
    Exact, certified minimum-|dv| avoidance burn (keeps `problem` alive).
    """
    def __init__(self, problem: AvoidanceProblem, options: ExactAvoidanceOptions = ...) -> None:
        ...
    def best_in(self, window: BurnWindow, step_s: float) -> AvoidanceBurn:
        ...
    def boundary_m(self) -> numpy.ndarray[typing.Any, numpy.dtype[numpy.float64]]:
        ...
    def plan_at(self, t_before_tca_s: float) -> AvoidanceBurn:
        """
        Minimum-|dv| burn t [s] before TCA; never raises for a numerical failure (see status).
        """
    def plan_at_many(self, t_before_tca_s: numpy.ndarray[typing.Any, numpy.dtype[numpy.float64]]) -> dict:
        """
        plan_at over an array of burn times in one call: dict of arrays (status as int AvoidanceStatus).
        """
    def problem(self) -> AvoidanceProblem:
        ...
class ExecutionError:
    """
    1-sigma execution errors of a burn: magnitude_fraction of |dv| along it, pointing_rad [rad] (|dv| pointing_rad on each axis across it).
    """
    def __init__(self, magnitude_fraction: float = 0.0, pointing_rad: float = 0.0) -> None:
        """
        InvalidArgument for a negative, NaN or too large error.
        """
    def __repr__(self) -> str:
        ...
    def none(self) -> bool:
        ...
    @property
    def magnitude_fraction(self) -> float:
        ...
    @property
    def pointing_rad(self) -> float:
        ...
class ExecutionErrorBurn(AvoidanceBurn):
    """
    A burn planned with its execution error in the Pc (pc_after includes it).
    """
    def __repr__(self) -> str:
        ...
    @property
    def burn_covariance_m2(self) -> numpy.ndarray[tuple[typing.Literal[2], typing.Literal[2]], numpy.dtype[numpy.float64]]:
        """
        (2, 2) A C_dv A^T [m^2] in the encounter plane
        """
    @property
    def dv_without_error_mps(self) -> float:
        ...
    @property
    def pc_after_without_error(self) -> float:
        ...
    @property
    def rays(self) -> int:
        ...
class ExecutionErrorOptions:
    def __init__(self) -> None:
        ...
    @property
    def random_starts(self) -> int:
        ...
    @random_starts.setter
    def random_starts(self, arg0: int) -> None:
        ...
    @property
    def scan_ratio(self) -> float:
        ...
    @scan_ratio.setter
    def scan_ratio(self, arg0: float) -> None:
        ...
    @property
    def scan_start_fraction(self) -> float:
        ...
    @scan_start_fraction.setter
    def scan_start_fraction(self, arg0: float) -> None:
        ...
    @property
    def seed(self) -> int:
        ...
    @seed.setter
    def seed(self, arg0: int) -> None:
        ...
class ExecutionErrorPlanner:
    """
    Least-|dv| burn with the burn's execution error in the Pc: a multistart local search over directions, not certified (status uncertified); keeps `problem` alive.
    """
    def __init__(self, problem: AvoidanceProblem, error: ExecutionError, options: ExecutionErrorOptions = ...) -> None:
        ...
    def best_in(self, window: BurnWindow, step_s: float) -> ExecutionErrorBurn:
        ...
    def plan_at(self, t_before_tca_s: float) -> ExecutionErrorBurn:
        """
        The burn t [s] before TCA; never raises for a numerical failure (see status).
        """
    def ray_crossing(self, t_before_tca_s: float, direction: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]], s_ref_mps: float, ratio: float = 1.1) -> typing.Any:
        """
        Least |dv| [m/s] along `direction` meeting the threshold (first crossing), or None.
        """
class PcCriterion(TcaCriterion):
    """
    The avoidance requirement as a TcaCriterion (keeps `problem` alive).
    """
    def __init__(self, problem: AvoidanceProblem) -> None:
        ...
class PropellantModel:
    """
    Thruster (maximum I_sp) and pre-burn mass [kg].
    """
    mass_kg: float
    thruster: Thruster
    def __init__(self, thruster: Thruster, mass_kg: float = 1.0) -> None:
        ...
    def propellant_kg(self, dv_mps: float) -> float:
        ...
class Pc2dUsage:
    """
    Usage checks of the 2-D Pc: indicators, flags (see docs/conjunction.md) and the curvilinear peak of the collision rate.
    """
    def __repr__(self) -> str:
        ...
    @property
    def curvilinear_converged(self) -> bool:
        ...
    @property
    def extended(self) -> float:
        """
        duration / shorter period
        """
    @property
    def flag_list(self) -> str:
        """
        flags joined by ';' ('' when none)
        """
    @property
    def flags(self) -> list[str]:
        """
        names of the violated checks
        """
    @property
    def inaccurate(self) -> float:
        """
        1 - exp(-|ln(Nc2D / Pc2D)|), small-HBR estimate
        """
    @property
    def log_correction(self) -> float:
        """
        ln(Nc2D / Pc2D) estimate
        """
    @property
    def npd_object1(self) -> bool:
        ...
    @property
    def npd_object2(self) -> bool:
        ...
    @property
    def npd_relative(self) -> bool:
        ...
    @property
    def offset(self) -> float:
        """
        max |encounter bound| / shorter period
        """
    @property
    def period_min_s(self) -> float:
        ...
    @property
    def sigma_curvilinear_s(self) -> float:
        ...
    @property
    def t_curvilinear_s(self) -> float:
        ...
    @property
    def t_end_s(self) -> float:
        ...
    @property
    def t_start_s(self) -> float:
        ...
class PcDilution:
    """
    2-D Pc over a covariance scale factor: its maximum and the dilution region.
    """
    def __repr__(self) -> str:
        ...
    @property
    def at_range_end(self) -> bool:
        ...
    @property
    def diluted(self) -> bool:
        """
        scale_at_max < 1
        """
    @property
    def pc_at_one(self) -> float:
        ...
    @property
    def pc_max(self) -> float:
        ...
    @property
    def scale_at_max(self) -> float:
        """
        factor on the covariance
        """
class PcRecommendation:
    """
    The recommended Pc, its method and why 2-D was not used.
    """
    def __repr__(self) -> str:
        ...
    @property
    def method(self) -> str:
        """
        '2d', 'nc2d' or 'nc3d'
        """
    @property
    def pc(self) -> float:
        ...
    @property
    def reason(self) -> str:
        ...
class PcMethodBurn:
    """
    A burn sized on the chosen method's Pc, with that Pc before and after.
    """
    def __repr__(self) -> str:
        ...
    @property
    def burn(self) -> AvoidanceBurn:
        ...
    @property
    def evaluations(self) -> int:
        ...
    @property
    def method(self) -> str:
        ...
    @property
    def pc_after(self) -> float:
        ...
    @property
    def pc_after_without_error(self) -> float:
        """
        with an execution error (plan_pc_method_constrained_burn): the method's Pc of the same burn without it; NaN otherwise
        """
    @property
    def pc_before(self) -> float:
        ...
class PcMonteCarloResult:
    """
    Monte Carlo Pc with its Clopper-Pearson 95 % interval.
    """
    def __repr__(self) -> str:
        ...
    @property
    def accuracy_reached(self) -> bool:
        ...
    @property
    def exact_trials(self) -> int:
        ...
    @property
    def hits(self) -> int:
        ...
    @property
    def lower95(self) -> float:
        ...
    @property
    def pc(self) -> float:
        ...
    @property
    def trials(self) -> int:
        ...
    @property
    def unconverged_trials(self) -> int:
        ...
    @property
    def upper95(self) -> float:
        ...
    @property
    def window_end_s(self) -> float:
        ...
    @property
    def window_start_s(self) -> float:
        ...
class ReturnWindow:
    """
    Return-burn times in seconds AFTER TCA: the first burn no earlier than start_after_tca_s, the second no later than end_after_tca_s (0 <= start < end).
    """
    @staticmethod
    def after_within(after_s: float, within_s: float) -> ReturnWindow:
        """
        {after_s, after_s + within_s} (the CLIs' --restitution-after-h / --restitution-within-h).
        """
    def __init__(self, start_after_tca_s: float, end_after_tca_s: float) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def length_s(self) -> float:
        ...
    def validate(self, what: str = 'return window') -> None:
        ...
    @property
    def end_after_tca_s(self) -> float:
        """
        [s after TCA]
        """
    @end_after_tca_s.setter
    def end_after_tca_s(self, arg0: float) -> None:
        ...
    @property
    def start_after_tca_s(self) -> float:
        """
        [s after TCA]
        """
    @start_after_tca_s.setter
    def start_after_tca_s(self, arg0: float) -> None:
        ...
class CwReturn:
    """
    A two-impulse CW return: the relative state is zero after the second burn.
    """
    def __repr__(self) -> str:
        ...
    @property
    def drift_scale_m(self) -> float:
        """
        |r| + |v| / n at t_2 without the return [m]: the drift it removes
        """
    @property
    def dv_1_mps(self) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        """
        (3,) CW frame at the first return burn [m/s]
        """
    @property
    def dv_2_mps(self) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        """
        (3,) CW frame at the second return burn [m/s]
        """
    @property
    def dv_total_mps(self) -> float:
        """
        |dv_1| + |dv_2| [m/s]
        """
    @property
    def t_1_after_tca_s(self) -> float:
        ...
    @property
    def t_2_after_tca_s(self) -> float:
        ...
class ReturnSearchOptions:
    """
    Grid and refinement settings of optimise_return.
    """
    grid_points_per_period: int
    max_evaluations_per_refinement: int
    max_grid_intervals: int
    min_grid_intervals: int
    refine_candidates: int
    def __init__(self) -> None:
        ...
    def validate(self) -> None:
        ...
class ReturnAfterBurn:
    """
    The optimal return after one planner's burn.
    """
    def __repr__(self) -> str:
        ...
    @property
    def dv_total_mps(self) -> float:
        """
        |dv| of the burn + |dv_1| + |dv_2| [m/s]
        """
    @property
    def return_optimum(self) -> ReturnOptimum:
        ...
    @property
    def state_at_tca(self) -> numpy.ndarray[tuple[typing.Literal[6], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        """
        (6,) CW state at TCA after the burn [m, m/s]
        """
class ReturnOptimum:
    """
    The optimum return over a window, and how it was found.
    """
    def __repr__(self) -> str:
        ...
    @property
    def grid_evaluations(self) -> int:
        ...
    @property
    def grid_intervals(self) -> int:
        ...
    @property
    def manoeuvre(self) -> CwReturn:
        ...
    @property
    def message(self) -> str:
        ...
    @property
    def refinement_evaluations(self) -> int:
        ...
    @property
    def status(self) -> PlanStatus:
        ...
class RestitutionOptions:
    """
    Settings of the joint (avoidance + return) search.
    """
    direction_grid_points: int
    direction_refinements: int
    return_search: ReturnSearchOptions
    def __init__(self) -> None:
        ...
    def validate(self) -> None:
        ...
class RestitutionPlan:
    """
    An avoidance burn, its optimal return, and the total.
    """
    def __repr__(self) -> str:
        ...
    @property
    def dv_avoid_mps(self) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        """
        (3,) CW frame at the avoidance burn [m/s]
        """
    @property
    def dv_avoid_norm_mps(self) -> float:
        ...
    @property
    def dv_total_mps(self) -> float:
        """
        |dv_avoid| + |dv_return_1| + |dv_return_2|
        """
    @property
    def exit_axis(self) -> Axis:
        ...
    @property
    def message(self) -> str:
        ...
    @property
    def r_tca_m(self) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        """
        (3,) CW position at TCA [m], outside the box
        """
    @property
    def return_optimum(self) -> ReturnOptimum:
        ...
    @property
    def status(self) -> PlanStatus:
        ...
    @property
    def t_avoid_before_tca_s(self) -> float:
        ...
class PcRestitutionOptions:
    """
    Grid and refinement settings of plan_pc_minimum_total.
    """
    boundary_angles: int
    max_evaluations_per_refinement: int
    null_points: int
    refinements: int
    return_search: ReturnSearchOptions
    def __init__(self) -> None:
        ...
    def validate(self) -> None:
        ...
class PcRestitutionPlan:
    """
    A Pc-sized avoidance burn, its optimal return and the total.
    """
    def __repr__(self) -> str:
        ...
    @property
    def alpha_step_rad(self) -> float:
        """
        joint search: boundary-angle grid step, the resolution it is global to
        """
    @property
    def burn(self) -> AvoidanceBurn:
        """
        the avoidance burn (RTN at the burn), Pc after it
        """
    @property
    def dv_total_mps(self) -> float:
        """
        |dv_avoid| + |dv_return_1| + |dv_return_2|
        """
    @property
    def grid_candidates(self) -> int:
        ...
    @property
    def message(self) -> str:
        ...
    @property
    def return_optimum(self) -> ReturnOptimum:
        ...
    @property
    def status(self) -> PlanStatus:
        ...
    @property
    def zeta_step_mps(self) -> float:
        """
        joint search: null-direction grid step
        """
class MultiAvoidanceOptions:
    """
    Settings of MultiConjunctionPlanner.
    """
    active_tolerance: float
    certificate_gap: float
    kkt_tolerance: float
    lower_bound_shortcut: bool
    refinements: int
    single: ExactAvoidanceOptions
    def __init__(self) -> None:
        ...
class MultiConjunctionOutcome:
    """
    What the burn does to one of the conjunctions.
    """
    @property
    def log_pc_after(self) -> float:
        ...
    @property
    def miss_after_m(self) -> numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        """
        (2,) [m]
        """
    @property
    def miss_before_m(self) -> numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        """
        (2,) [m]
        """
    @property
    def pc_after(self) -> float:
        ...
    @property
    def pc_before(self) -> float:
        ...
    @property
    def t_before_tca_s(self) -> float:
        """
        its own lead time [s]
        """
    @property
    def violation_after(self) -> float:
        ...
class MultiAvoidanceBurn(Burn):
    """
    One burn for several conjunctions (Burn's fields, t_before_tca_s before the earliest TCA).
    """
    def __repr__(self) -> str:
        ...
    def miss_after_min_m(self) -> float:
        ...
    def miss_before_min_m(self) -> float:
        ...
    def pc_after_max(self) -> float:
        ...
    def pc_before_max(self) -> float:
        ...
    @property
    def certified_global(self) -> bool:
        """
        True when the burn attains lower_bound_mps (proven global); False: global to the grid
        """
    @property
    def conjunctions(self) -> list[MultiConjunctionOutcome]:
        ...
    @property
    def lower_bound_mps(self) -> float:
        """
        largest single-conjunction minimum: no burn avoiding all is smaller
        """
    @property
    def t_before_first_tca_s(self) -> float:
        """
        [s before the earliest TCA]: t_before_tca_s
        """
class MultiConjunctionPlanner:
    """
    Minimum-|dv| single burn keeping several conjunctions of the same manoeuvring object within their requirements, each at its own lead time.
    """
    def __init__(self, problems: list[AvoidanceProblem], tca_offsets_s: list[float], options: MultiAvoidanceOptions = ...) -> None:
        """
        problems: AvoidanceProblems of one manoeuvring object; tca_offsets_s[i] = TCA_i - earliest TCA [s].
        """
    def __len__(self) -> int:
        ...
    def best_in(self, window: BurnWindow, step_s: float) -> MultiAvoidanceBurn:
        """
        The burn of least |dv| over `window` [s before the earliest TCA].
        """
    def plan_at(self, t_before_first_tca_s: float) -> MultiAvoidanceBurn:
        """
        Minimum-|dv| burn t [s] before the earliest TCA (InvalidArgument unless t > 0).
        """
    def shortest_period_s(self) -> float:
        ...
    def tca_offset_s(self, i: int) -> float:
        ...
class BlackoutWindow:
    """
    Burn times from_s..to_s [s before TCA] (ends included) at which no burn is possible.
    """
    from_s: float
    to_s: float
    @staticmethod
    def hours(a_h: float, b_h: float) -> BlackoutWindow:
        """
        The window between two times in hours before TCA, in either order.
        """
    def __init__(self) -> None:
        ...
    def contains(self, t_before_tca_s: float) -> bool:
        ...
    def validate(self) -> None:
        ...
class OperationalConstraints:
    """
    trigger_pc (None: the target) and blackout windows of a plan.
    """
    blackouts: list[BlackoutWindow]
    trigger_pc: float | None
    def __init__(self) -> None:
        ...
    def blacked_out(self, t_before_tca_s: float) -> bool:
        ...
    def check_window(self, window: BurnWindow, step_s: float) -> list[str]:
        """
        NoSolution when every burn time of the window is blacked out; the warnings otherwise.
        """
    def triggered(self, pc_before: float, needed_by_target: bool) -> bool:
        ...
    def validate(self, target_pc: float) -> None:
        """
        InvalidArgument for a trigger outside (0, 1), a target above it, or a bad blackout.
        """
class FixedAxisBurn(AvoidanceBurn):
    """
    A burn dv = s * axis of least |s|.
    """
    @property
    def s_minus_mps(self) -> float:
        ...
    @property
    def s_mps(self) -> float:
        ...
    @property
    def s_plus_mps(self) -> float:
        ...
class FixedAxisPlanner:
    """
    The exact least burn along a fixed RTN axis.
    """
    def __init__(self, problem: AvoidanceProblem, axis_rtn: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]) -> None:
        ...
    def plan_at(self, t_before_tca_s: float) -> FixedAxisBurn:
        ...
    @property
    def axis(self) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
class AggregatePcOptions:
    """
    Settings of AggregatePcPlanner.
    """
    aggregate: bool
    axis: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]] | None
    certificate_gap: float
    kkt_tolerance: float
    line_scan_points: int
    def __init__(self) -> None:
        ...
class AggregateAvoidanceBurn(MultiAvoidanceBurn):
    """
    A several-conjunction burn with the aggregate Pc.
    """
    @property
    def pc_aggregate_after(self) -> float:
        ...
    @property
    def pc_aggregate_before(self) -> float:
        ...
    @property
    def upper_bound_mps(self) -> float:
        ...
class AggregatePcPlanner:
    """
    One burn with 1 - prod(1 - Pc_i) <= max_pc over several conjunctions.
    """
    def __init__(self, conjunctions: list[Conjunction], hbr_m: list[float], max_pc: float, manoeuvring_object: int = 1, options: AggregatePcOptions = ...) -> None:
        ...
    def __len__(self) -> int:
        ...
    def pc_after(self, t_before_first_tca_s: float, dv_rtn_mps: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]) -> list[float]:
        ...
    def pc_before(self) -> float:
        ...
    def plan_at(self, t_before_first_tca_s: float) -> AggregateAvoidanceBurn:
        ...
    def unburnt(self, t_before_first_tca_s: float) -> AggregateAvoidanceBurn:
        ...
def aggregate_pc(pc: list[float]) -> float:
    """
    1 - prod(1 - pc_i).
    """
@typing.overload
def box_exit_min_dv(orbit: CircularOrbit, t_before_tca_s: float, box: ProximityBox) -> BoxExitManoeuvre:
    """
    Exact minimum-delta-v impulse that leaves `box` at TCA for a burn t_before_tca_s [s] (> 0) before TCA. A float gives a BoxExitManoeuvre; an array gives BoxExitArrays (one call, no Python loop). Raises InvalidArgument for a bad orbit, box or burn time (phase n t beyond constants.max_burn_phase_rad, a box not smaller than the orbit, dv at or above the speed of light).
    """
@typing.overload
def box_exit_min_dv(orbit: CircularOrbit, t_before_tca_s: numpy.ndarray[typing.Any, numpy.dtype[numpy.float64]], box: ProximityBox) -> BoxExitArrays:
    ...
def box_exit_window_optimum(orbit: CircularOrbit, window: BurnWindow, box: ProximityBox, grid_points_per_period: int = 64) -> BoxExitWindowOptimum:
    """
    Exact box-exit optimum over the burn times of `window` [s before TCA]: critical points bracketed on a grid of grid_points_per_period (>= 16) per orbit and refined by bisection. Raises InvalidArgument, or ConvergenceError if a bracketed critical point cannot be refined.
    """
def burn_covariance_rtn(dv_rtn_mps: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]], error: ExecutionError) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[3]], numpy.dtype[numpy.float64]]:
    """
    (3, 3) C_dv [m^2/s^2], RTN at the burn: (p |dv|)^2 along the burn, (d |dv|)^2 across it.
    """
def circular_mu_I(at_A: KeplerState, rho_m: float) -> float:
    """
    Eq. (24): circular-transition mu_I,c [m^3/s^2] for the state at A, rho = gamma r_s [m].
    """
def compensate_debye(ideal: ChargeSchedule, pair: ChargedPair, r_o_m: float, rho_m: float, debye_length_m: float, options: CompensationOptions = ...) -> CompensatedSchedule:
    """
    Re-targets `ideal` so that the shielded flight keeps r_min = rho [m] and exits at r_o [m]. Shooting failures are converged = False with a message, never raised.
    """
def conjunction_from_cdm(cdm: Cdm) -> Conjunction:
    """
    The conjunction in SI units, inertial frame (EME2000/GCRF/ICRF; ITRF velocities made inertial).
    """
def conjunction_pc(conjunction: Conjunction, hbr_m: float, convention: MissConvention = ..., options: Pc2dOptions = ...) -> ConjunctionPc:
    """
    2-D Pc of a conjunction at the message's TCA with hard-body radius hbr_m [m]; ConvergenceError if the integral does not reach its tolerance (never converged=False).
    """
def constrained_best_in(planner: ExactAvoidancePlanner, constraints: OperationalConstraints, window: BurnWindow, step_s: float) -> AvoidanceBurn:
    """
    The least burn over the window, never at a blacked-out time (NoSolution: all blacked out).
    """
def constrained_plan_at(planner: ExactAvoidancePlanner, constraints: OperationalConstraints, t_before_tca_s: float) -> AvoidanceBurn:
    """
    The exact planner's burn at t under the trigger and blackouts (status blackout inside one).
    """
def critical_impact_parameter_m(r_o_m: float, r_s_m: float) -> float:
    """
    Theorem 3 corrected: d* = r_s sqrt(r_o / (3 r_o - 2 r_s)) [m].
    """
def cw_derivative(state: numpy.ndarray[tuple[typing.Literal[6], typing.Literal[1]], numpy.dtype[numpy.float64]], n_radps: float) -> numpy.ndarray[tuple[typing.Literal[6], typing.Literal[1]], numpy.dtype[numpy.float64]]:
    """
    Right-hand side of the CW equations d/dt [r, v] [m/s, m/s^2].
    """
@typing.overload
def cw_phi_rr(n_radps: float, t_s: float) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[3]], numpy.dtype[numpy.float64]]:
    """
    CW position-from-position block Phi_rr(t) (memo Eq. 1). n_radps: mean motion [rad/s]; t_s: elapsed time [s], a float or an array (result shape t.shape + (3, 3)).
    """
@typing.overload
def cw_phi_rr(n_radps: float, t_s: numpy.ndarray[typing.Any, numpy.dtype[numpy.float64]]) -> numpy.ndarray[typing.Any, numpy.dtype[numpy.float64]]:
    """
    CW position-from-position block Phi_rr(t) (memo Eq. 1). n_radps: mean motion [rad/s]; t_s: elapsed time [s], a float or an array (result shape t.shape + (3, 3)).
    """
@typing.overload
def cw_phi_rv(n_radps: float, t_s: float) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[3]], numpy.dtype[numpy.float64]]:
    """
    CW position-from-velocity block Phi_rv(t) [s]: r(t) = Phi_rv v0 for r0 = 0 (memo Eq. 1). t_s a float or an array (result t.shape + (3, 3)).
    """
@typing.overload
def cw_phi_rv(n_radps: float, t_s: numpy.ndarray[typing.Any, numpy.dtype[numpy.float64]]) -> numpy.ndarray[typing.Any, numpy.dtype[numpy.float64]]:
    """
    CW position-from-velocity block Phi_rv(t) [s]: r(t) = Phi_rv v0 for r0 = 0 (memo Eq. 1). t_s a float or an array (result t.shape + (3, 3)).
    """
@typing.overload
def cw_phi_vr(n_radps: float, t_s: float) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[3]], numpy.dtype[numpy.float64]]:
    """
    CW velocity-from-position block Phi_vr(t) [1/s]. t_s a float or an array.
    """
@typing.overload
def cw_phi_vr(n_radps: float, t_s: numpy.ndarray[typing.Any, numpy.dtype[numpy.float64]]) -> numpy.ndarray[typing.Any, numpy.dtype[numpy.float64]]:
    """
    CW velocity-from-position block Phi_vr(t) [1/s]. t_s a float or an array.
    """
@typing.overload
def cw_phi_vv(n_radps: float, t_s: float) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[3]], numpy.dtype[numpy.float64]]:
    """
    CW velocity-from-velocity block Phi_vv(t) (dimensionless). t_s a float or an array.
    """
@typing.overload
def cw_phi_vv(n_radps: float, t_s: numpy.ndarray[typing.Any, numpy.dtype[numpy.float64]]) -> numpy.ndarray[typing.Any, numpy.dtype[numpy.float64]]:
    """
    CW velocity-from-velocity block Phi_vv(t) (dimensionless). t_s a float or an array.
    """
@typing.overload
def cw_propagate(state: numpy.ndarray[tuple[typing.Literal[6], typing.Literal[1]], numpy.dtype[numpy.float64]], n_radps: float, t_s: float) -> numpy.ndarray[tuple[typing.Literal[6], typing.Literal[1]], numpy.dtype[numpy.float64]]:
    """
    CW state [m, m/s] (6,) propagated by t_s [s].
    """
@typing.overload
def cw_propagate(state: numpy.ndarray[tuple[typing.Literal[6], typing.Literal[1]], numpy.dtype[numpy.float64]], n_radps: float, t_s: numpy.ndarray[typing.Any, numpy.dtype[numpy.float64]]) -> numpy.ndarray[typing.Any, numpy.dtype[numpy.float64]]:
    """
    CW state [m, m/s] (6,) propagated to each time of the array t_s [s]: result t.shape + (6,).
    """
def cw_return(orbit: CircularOrbit, state_at_tca: numpy.ndarray[tuple[typing.Literal[6], typing.Literal[1]], numpy.dtype[numpy.float64]], t_1_after_tca_s: float, t_2_after_tca_s: float) -> CwReturn:
    """
    The return with burns t_1 and t_2 [s after TCA] from the CW state at TCA; InvalidArgument at a singular transfer time (in-plane at whole orbits and where tan(nT/2) = 3nT/8, out-of-plane every half orbit).
    """
def cw_state_at_tca_after_impulse(n_radps: float, dv_mps: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]], t_before_tca_s: float) -> numpy.ndarray[tuple[typing.Literal[6], typing.Literal[1]], numpy.dtype[numpy.float64]]:
    """
    (6,) CW state at TCA [m, m/s] after an impulse t_before_tca_s [s] before TCA from rest at the reference.
    """
@typing.overload
def cw_stm(n_radps: float, t_s: float) -> numpy.ndarray[tuple[typing.Literal[6], typing.Literal[6]], numpy.dtype[numpy.float64]]:
    """
    Full 6x6 CW state-transition matrix, x(t) = Phi(t) x(0), state [x, y, z, xdot, ydot, zdot] [m, m/s]. t_s a float or an array (result t.shape + (6, 6)).
    """
@typing.overload
def cw_stm(n_radps: float, t_s: numpy.ndarray[typing.Any, numpy.dtype[numpy.float64]]) -> numpy.ndarray[typing.Any, numpy.dtype[numpy.float64]]:
    """
    Full 6x6 CW state-transition matrix, x(t) = Phi(t) x(0), state [x, y, z, xdot, ydot, zdot] [m, m/s]. t_s a float or an array (result t.shape + (6, 6)).
    """
def debye_factor(r_m: numpy.ndarray[typing.Any, numpy.dtype[numpy.float64]], debye_length_m: numpy.ndarray[typing.Any, numpy.dtype[numpy.float64]]) -> typing.Any:
    """
    Debye shielding factor (1 + r/lambda) exp(-r/lambda) of Eqs. (2)-(5); 1 for lambda = inf. Vectorised.
    """
def encounter_geometry(conjunction: Conjunction) -> EncounterGeometry:
    ...
def encounter_sample_count(schedule: ChargeSchedule, sample_interval_s: float) -> float:
    ...
def exhaust_velocity_mps(isp_s: numpy.ndarray[typing.Any, numpy.dtype[numpy.float64]], g0_mps2: numpy.ndarray[typing.Any, numpy.dtype[numpy.float64]] = 9.81) -> typing.Any:
    """
    Memo Eq. (2): v_e = I_sp g0 [m/s]. Vectorised.
    """
def find_regime(name: str) -> RegimePreset:
    """
    'leo' or 'geo'; InvalidArgument otherwise.
    """
def find_thruster(name: str) -> Thruster:
    """
    The thruster called `name`; InvalidArgument otherwise.
    """
def find_trigger_point(relative: KeplerState, r_o_m: float) -> TriggerPoint:
    ...
def fly_encounter(initial: TwoCraftState, pair: ChargedPair, schedule: ChargeSchedule, debye_length_m: float, sample_interval_s: float, options: SimulationOptions = ..., integrator: FlightIntegrator = ...) -> tuple:
    """
    The whole encounter (drift to A = phase 0, charged phases 1-3, coast = 4) sampled every sample_interval_s [s]: returns (SimulationResult, dict of NumPy arrays t_s, phase, relative_r_m, relative_v_mps, r1_m, r2_m (inertial, [m])).
    """
def fly_schedule(schedule: ChargeSchedule, debye_length_m: float, integrator: FlightIntegrator = ..., cvode: SimulationOptions = ..., quadrature: ShieldedFlightOptions = ...) -> SimulationResult:
    """
    Flies `schedule` at Debye length [m] by the chosen integrator; a SimulationResult either way.
    """
def fly_schedule_shielded(schedule: ChargeSchedule, debye_length_m: float, options: ShieldedFlightOptions = ...) -> ShieldedFlight:
    """
    Quadrature flight of `schedule` from its point A.
    """
def intrack_theory_dv_mps(n_radps: numpy.ndarray[typing.Any, numpy.dtype[numpy.float64]], t_before_tca_s: numpy.ndarray[typing.Any, numpy.dtype[numpy.float64]], intrack_half_m: numpy.ndarray[typing.Any, numpy.dtype[numpy.float64]]) -> typing.Any:
    """
    Memo Eq. (6) magnitude: in-track-only impulse [m/s] reaching the in-track face, y_p / |4 sin(nt)/n - 3t|; inf where in-track thrust cannot move y at TCA. Vectorised.
    """
def maximum_relative_speed_mps(pair: ChargedPair, q_max_c2: float, r_o_m: float, r_s_m: float, d_m: float) -> float:
    """
    Eq. (63) corrected: largest turnable speed [m/s].
    """
def memo_orbit_from_altitude(altitude_m: float) -> CircularOrbit:
    """
    Circular orbit at altitude_m [m] with the memo's mu and the WGS-84 radius.
    """
def minimum_phase_I_charge_product_c2(pair: ChargedPair, r_o_m: float, r_s_m: float, d_m: float, v0_mps: float) -> float:
    """
    Eq. (61): lower bound of Q_I [C^2].
    """
def nc2d(conjunction: Conjunction, hbr_m: float) -> Nc2dResult:
    """
    Nc2D of a conjunction for a combined HBR [m].
    """
def nc3d(conjunction: Conjunction, hbr_m: float) -> Nc3dResult:
    """
    Nc3D of a conjunction for a combined HBR [m].
    """
def nlopt_cross_check(burn: Burn, model: LinearTransitionModel, criterion: TcaCriterion, dv_max_mps: typing.SupportsFloat | typing.SupportsIndex = 100.0, options: NloptOptions = ...) -> NloptCrossCheck:
    """
    Any planner's burn (a Burn) checked by solve_nlopt at its time with `model` and `criterion` (the cross-check of cavoid-sweep --method both and cavoid-cdm plan --nlopt). `model` and `criterion` may be Python subclasses.
    """
def optimise_mu_I(initial: TwoCraftState, pair: ChargedPair, request: ScheduleRequest, cost: ChargeCost, mu_I_max_abs: float = 0.0) -> MuIOptimum:
    """
    Minimises J1 or J2 over |mu_I| in (|mu_I,c|, mu_I_max_abs] (<= 0: 100 |mu_I,c|) for the request's branch.
    """
def optimise_return(orbit: CircularOrbit, state_at_tca: numpy.ndarray[tuple[typing.Literal[6], typing.Literal[1]], numpy.dtype[numpy.float64]], window: ReturnWindow, options: ReturnSearchOptions = ...) -> ReturnOptimum:
    """
    Minimum |dv_1| + |dv_2| over return burns in `window` from the CW state at TCA (global to the grid's resolution; see restitution.hpp).
    """
def parse_cdm(text: str, source_name: str = '<string>') -> Cdm:
    """
    Parses a CDM held in a str, KVN or XML. InvalidArgument naming source, line and keyword.
    """
def parse_thrust_axis(text: str) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]:
    """
    radial, intrack, crosstrack or 'R,T,N' as a unit vector (RTN at the burn).
    """
def pc_2d(miss_m: numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]], covariance_m2: numpy.ndarray[tuple[typing.Literal[2], typing.Literal[2]], numpy.dtype[numpy.float64]], hbr_m: float, options: Pc2dOptions = ...) -> Pc2dResult:
    """
    2-D Pc of a hard-body disk of radius hbr_m [m] for a relative position ~ N(miss_m (2,) [m], covariance_m2 (2, 2) [m^2]). InvalidArgument for bad input.
    """
def pc_2d_usage(conjunction: Conjunction, hbr_m: float) -> Pc2dUsage:
    """
    Usage checks of the 2-D Pc for a conjunction and combined HBR [m].
    """
def pc_dilution(conjunction: Conjunction, hbr_m: float) -> PcDilution:
    """
    Dilution analysis of the conjunction's 2-D Pc (scales 1e-6 to 1e6).
    """
def pc_monte_carlo(conjunction: Conjunction, hbr_m: float, relative_accuracy: float = 0.1, max_trials: int = 10000000000, seed: int = 1, threads: int = 0) -> PcMonteCarloResult:
    """
    Two-body Monte Carlo Pc from TCA; the same result for any number of threads.
    """
def plan_avoidance_then_return(orbit: CircularOrbit, box: ProximityBox, t_avoid_before_tca_s: float, window: ReturnWindow, options: RestitutionOptions = ...) -> RestitutionPlan:
    """
    The minimum-dv box exit at t_avoid_before_tca_s followed by its optimal return in `window`.
    """
def plan_debye_robust(ideal: ChargeSchedule, pair: ChargedPair, r_o_m: float, rho_m: float, request: RobustDebyeRequest) -> RobustSchedule:
    """
    The least-J2 compensated schedule that keeps r_min >= rho over the request's Debye range; NoSolution when none does.
    """
def plan_minimum_total(orbit: CircularOrbit, box: ProximityBox, t_avoid_before_tca_s: float, window: ReturnWindow, options: RestitutionOptions = ...) -> RestitutionPlan:
    """
    The box-exit burn at t_avoid_before_tca_s that minimises avoidance + return in total (never dearer in total than plan_avoidance_then_return).
    """
def plan_pc_avoidance_then_return(planner: ExactAvoidancePlanner, t_before_tca_s: float, window: ReturnWindow, options: ReturnSearchOptions = ...) -> PcRestitutionPlan:
    """
    The planner's minimum-|dv| burn t_before_tca_s [s] before TCA followed by its optimal return in `window`.
    """
def plan_pc_best_time_by_total(planner: ExactAvoidancePlanner, window: BurnWindow, step_s: float, return_window: ReturnWindow, options: ReturnSearchOptions = ...) -> PcRestitutionPlan:
    """
    The burn time in `window` where the minimum-|dv| burn plus its optimal return costs least, and that plan.
    """
def plan_pc_minimum_total(planner: ExactAvoidancePlanner, t_before_tca_s: float, window: ReturnWindow, options: PcRestitutionOptions = ...) -> PcRestitutionPlan:
    """
    The burn meeting the planner's requirement that minimises avoidance + return in total (global to the grid resolution it reports; never dearer than plan_pc_avoidance_then_return).
    """
def plan_pc_return_after_burn(problem: AvoidanceProblem, burn: AvoidanceBurn, window: ReturnWindow, options: ReturnSearchOptions = ...) -> PcRestitutionPlan:
    """
    The optimal CW return in `window` after a given avoidance burn of the problem (e.g. a fixed-axis one, FixedAxisPlanner / constrained_plan_at): its state at TCA about the problem's reference orbit, then optimise_return; the return burns are free in direction. A not_needed burn is no impulse (a zero return); a failed or blackout burn gives a failed plan.
    """
def plan_pc_method_burn(problem: AvoidanceProblem, conjunction: Conjunction, method: str, t_before_tca_s: float) -> PcMethodBurn:
    """
    The burn t_before_tca_s [s] before TCA bringing the method's ('2d', 'nc2d', 'nc3d') Pc to the problem's max_pc; uncertified for nc2d/nc3d (a 1-D search, not a proven minimum).
    """
def plan_three_phase(initial: TwoCraftState, pair: ChargedPair, request: ScheduleRequest) -> ChargeSchedule:
    """
    Plans the three-phase schedule. InvalidArgument for bad input, NoSolution for valid input without a schedule (the message says which condition fails), ConvergenceError if the t_B search fails.
    """
def propagate_shielded_phase(start: KeplerState, mu_m3ps2: float, debye_length_m: float, duration_s: float, options: ShieldedFlightOptions = ...) -> ShieldedPhase:
    """
    Flies the relative state `start` for duration_s [s] under mu [m^3/s^2] and Debye length [m] by energy / angular-momentum quadrature (no ODE). ConvergenceError if a quadrature fails.
    """
def propellant_from_final_mass_kg(dv_mps: numpy.ndarray[typing.Any, numpy.dtype[numpy.float64]], exhaust_velocity_mps: numpy.ndarray[typing.Any, numpy.dtype[numpy.float64]], final_mass_kg: numpy.ndarray[typing.Any, numpy.dtype[numpy.float64]]) -> typing.Any:
    """
    Memo Eq. (9): propellant [kg] for dv [m/s] given the post-burn mass [kg]. Vectorised.
    """
def propellant_from_initial_mass_kg(dv_mps: numpy.ndarray[typing.Any, numpy.dtype[numpy.float64]], exhaust_velocity_mps: numpy.ndarray[typing.Any, numpy.dtype[numpy.float64]], initial_mass_kg: numpy.ndarray[typing.Any, numpy.dtype[numpy.float64]]) -> typing.Any:
    """
    Memo Eqs. (7)-(8): propellant [kg] for dv [m/s] given the pre-burn mass [kg]. Vectorised.
    """
def read_cdm_file(path: str) -> Cdm:
    """
    Reads and parses a CDM file (IoError if unreadable).
    """
def read_conjunction(path: str) -> Conjunction:
    """
    read_cdm_file then conjunction_from_cdm.
    """
def recommend_pc(pc_2d: float, usage: Pc2dUsage, nc2d: float | None = None, nc3d: float | None = None) -> PcRecommendation:
    """
    CARA's multi-step choice among 2-D Pc, Nc2D and Nc3D.
    """
def recompute_relative_state(cdm: Cdm) -> None:
    """
    Sets MISS_DISTANCE, RELATIVE_SPEED and the RTN relative state of `cdm` (in place) from its two state vectors, for writing a predicted message after changing a state.
    """
def regime_presets() -> list[RegimePreset]:
    """
    LEO (800 km, box 0.2/1/1 km) and GEO (35 786 km, 10/10/10 km).
    """
def pc_2d_usage(conjunction: Conjunction, hbr_m: float) -> Pc2dUsage:
    """
    Usage checks of the 2-D Pc for a conjunction and combined HBR [m].
    """
def pc_dilution(conjunction: Conjunction, hbr_m: float) -> PcDilution:
    """
    Dilution analysis of the conjunction's 2-D Pc (scales 1e-6 to 1e6).
    """
def pc_monte_carlo(conjunction: Conjunction, hbr_m: float, relative_accuracy: float = 0.1, max_trials: int = 10000000000, seed: int = 1, threads: int = 0) -> PcMonteCarloResult:
    """
    Two-body Monte Carlo Pc from TCA; the same result for any number of threads.
    """
def pc_with_execution_error(problem: AvoidanceProblem, t_before_tca_s: float, dv_rtn_mps: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]], error: ExecutionError) -> Pc2dResult:
    """
    2-D Pc after the burn with its execution error's covariance, mapped to TCA, added.
    """
def recommend_pc(pc_2d: float, usage: Pc2dUsage, nc2d: float | None = None, nc3d: float | None = None) -> PcRecommendation:
    """
    CARA's multi-step choice among 2-D Pc, Nc2D and Nc3D.
    """
def resolve_hard_body_radius(conjunction: Conjunction, user_hbr_m: float | None = None) -> HardBodyRadius:
    """
    The user's HBR [m] if given, else the CDM 2.0 HBRs summed, else COMMENT HBR; InvalidArgument if none.
    """
def return_after_burn(reference: CircularOrbit, burn: Burn, window: ReturnWindow, options: ReturnSearchOptions = ...) -> ReturnAfterBurn:
    """
    The optimal CW return about `reference` in `window` [s after TCA] after any planner's burn (a Burn: box exit, one Pc, several Pc; not_needed is no impulse). The keep-out at TCA is the caller's to check. InvalidArgument for a failed or blackout burn (no impulse), a burn time <= 0, or a bad window.
    """
def return_grid_intervals(orbit: CircularOrbit, window: ReturnWindow, options: ReturnSearchOptions = ...) -> int:
    """
    Grid intervals optimise_return uses across `window`; InvalidArgument beyond max_grid_intervals.
    """
def rtn_to_inertial(r_m: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]], v_mps: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[3]], numpy.dtype[numpy.float64]]:
    """
    (3, 3): columns R, T, N of the RTN frame of (r [m], v [m/s]) in the inertial frame.
    """
def run_sweep(sweep_case: SweepCase, settings: SweepSettings) -> dict:
    """
    The cavoid-sweep table as a dict of NumPy columns named as the CSV's (t_before_tca_s, dv_min_mps, dv_mps (N, 3) for dv_radial/intrack/crosstrack_mps, exit_axis 0/1/2, dv_intrack_theory_mps (inf where the CSV cell is empty), ddv_dt_mps_per_h; with NLopt dv_nlopt_mps, nlopt_rel_gap (NaN when failed), nlopt_status; with a thruster propellant_kg). Raises InvalidArgument as run_sweep does.
    """
def sample_schedule_shielded(schedule: ChargeSchedule, debye_length_m: float, sample_interval_s: float, on_sample: typing.Callable[[TrajectorySample], None], options: ShieldedFlightOptions = ...) -> SimulationResult:
    """
    The quadrature flight with samples every sample_interval_s [s] passed to on_sample(TrajectorySample).
    """
def simulate_schedule(schedule: ChargeSchedule, debye_length_m: float, options: SimulationOptions = ...) -> SimulationResult:
    """
    Flies `schedule` from A under Debye length [m] (inf: no shielding) with CVODE. InvalidArgument for a bad Debye length, IntegrationError if CVODE fails.
    """
def solve_avoidance_nlopt(problem: AvoidanceProblem, window: BurnWindow, dv_max_mps: float = 100.0, options: NloptOptions = ...) -> NloptResult:
    """
    NLopt multistart on the PcCriterion over `window`; never raises for a numerical failure.
    """
@typing.overload
def solve_nlopt(model: LinearTransitionModel, criterion: TcaCriterion, problem: ImpulsiveProblem, options: NloptOptions = ...) -> NloptResult:
    """
    Minimum |dv| [m/s] reaching `criterion` at TCA under linear dynamics `model` by NLopt multistart SLSQP, each point KKT-certified. `model` and `criterion` may be Python subclasses. Numerical failure is a status, not an exception; InvalidArgument for a bad problem or options; an exception raised by a Python override is re-raised.
    """
@typing.overload
def solve_nlopt(orbit: CircularOrbit, criterion: TcaCriterion, problem: ImpulsiveProblem, options: NloptOptions = ...) -> NloptResult:
    """
    The same with Clohessy-Wiltshire dynamics about `orbit`.
    """
def sweep_avoidance(planner: ExactAvoidancePlanner, window: BurnWindow, step_s: float, propellant: PropellantModel | None = None) -> dict:
    """
    Exact burns from window.t_max down to t_min in steps of step_s [s]: dict of NumPy columns.
    """
def sweep_debye_length(schedule: ChargeSchedule, pair: ChargedPair, r_o_m: float, rho_m: float, grid: DebyeSweepGrid, options: DebyeSweepOptions = ...) -> dict:
    """
    Flies `schedule` at every Debye length of `grid` in one call: a dict of NumPy columns debye_m, r_min_m, exit_angle_deg, exit_speed_change_mps (and with options.compensate: compensated_converged, compensated_r_min_m, extra_J1_c2, extra_J2_c2 [C^2]).
    """
def sweep_impact_parameter(base: TwoCraftState, pair: ChargedPair, request: ScheduleRequest, d_min_m: float, d_max_m: float, points: int, q_multiples: list[float], feasible_only: bool = True) -> list[ImpactParameterPoint]:
    """
    Fig. 8 sweep of the charge products against the impact parameter d [m], both ends included: for each d the circular row and one row per multiple k of Q_I,c; feasible_only drops the no_solution points.
    """
def sweep_mu_I(initial: TwoCraftState, pair: ChargedPair, request: ScheduleRequest, mu_min_abs: float, mu_max_abs: float, points: int, feasible_only: bool = True) -> list[MuIPoint]:
    """
    Fig. 10 sweep over |mu_I| [m^3/s^2], log-spaced, both ends included (<= 0: just above |mu_I,c| and 20 |mu_I,c|); feasible_only drops the no_solution points.
    """
def thruster_catalogue() -> list[Thruster]:
    """
    Memo Table 2, in the memo's order.
    """
def thruster_names() -> str:
    ...
def to_simulation_result(flight: ShieldedFlight) -> SimulationResult:
    ...
def utc_seconds_since_2000(text: str) -> float:
    """
    Seconds from 2000-01-01T00:00:00 UTC to a CCSDS date (YYYY-MM-DDThh:mm:ss[.d] or day-of-year YYYY-DDDThh:mm:ss[.d]), leap seconds not counted: for differences between TCAs.
    """
def worst_debye_length(schedule: ChargeSchedule, request: RobustDebyeRequest) -> WorstDebye:
    ...
def write_cdm_kvn(cdm: Cdm) -> str:
    """
    A KVN CDM as a str: parse_cdm(write_cdm_kvn(x)) == x. InvalidArgument for what would not read back.
    """
__version__: str = '0.1.0'
earth_rotation_rate_radps: float = 7.292115e-05
max_debye_sweep_points: int = 1000000
SolveStatus = PlanStatus
AvoidanceStatus = PlanStatus
optimize_mu_I = optimise_mu_I

SolveStatus: type[PlanStatus] = PlanStatus
PcMethodSeveralConstraints: type[PcMethodConstraints] = PcMethodConstraints
AvoidanceStatus: type[PlanStatus] = PlanStatus
optimize_mu_I: typing.Callable[..., MuIOptimum] = optimise_mu_I
class Dynamics:
    """
    Linear map of a burn and its verification: cw (Clohessy-Wiltshire, not verified), kepler (exact two-body map, verified under two-body), j2 (point mass + J2, verified under J2).
    
    Members:
    
      cw
    
      kepler
    
      j2
    """
    __members__: typing.ClassVar[dict[str, Dynamics]]
    cw: typing.ClassVar[Dynamics]
    j2: typing.ClassVar[Dynamics]
    kepler: typing.ClassVar[Dynamics]
    @typing.overload
    def __eq__(self, other: Dynamics) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: Dynamics) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @typing.overload
    def __str__(self) -> str:
        ...
    @typing.overload
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class VerificationOptions:
    """
    Settings of BurnVerifier (see docs/dynamics.md).
    """
    def __init__(self) -> None:
        ...
    @property
    def deviation_by_quadrature(self) -> bool:
        """
        the burn's deviation by variation of constants first (False: CVODE always)
        """
    @deviation_by_quadrature.setter
    def deviation_by_quadrature(self, arg0: bool) -> None:
        ...
    @property
    def max_iterations(self) -> int:
        ...
    @max_iterations.setter
    def max_iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_step_factor(self) -> float:
        ...
    @max_step_factor.setter
    def max_step_factor(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_tca_shift_s(self) -> float:
        ...
    @max_tca_shift_s.setter
    def max_tca_shift_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def relative_tolerance(self) -> float:
        """
        |Pc / max_pc - 1| accepted without refinement
        """
    @relative_tolerance.setter
    def relative_tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class VerifiedEncounter:
    """
    The encounter after a burn under the nonlinear dynamics.
    """
    @property
    def at_new_tca(self) -> Conjunction:
        """
        both states at the new TCA
        """
    @property
    def deviation_passes(self) -> int:
        """
        Picard passes of the deviation; 0: integrated by CVODE
        """
    @property
    def found(self) -> bool:
        """
        False: no range-rate root within max_tca_shift_s
        """
    @property
    def log_pc(self) -> float:
        ...
    @property
    def message(self) -> str:
        ...
    @property
    def miss_distance_m(self) -> float:
        ...
    @property
    def miss_m(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        (2,) encounter-plane miss at the new TCA [m]
        """
    @property
    def pc(self) -> float:
        ...
    @property
    def tca_shift_s(self) -> float:
        """
        new TCA - CDM TCA [s]
        """
    @property
    def violation(self) -> float:
        """
        ln(Pc / max_pc) or ln(min_miss / miss)
        """
class RefinedBurn:
    """
    A planned burn verified and refined under the nonlinear dynamics.
    """
    def __repr__(self) -> str:
        ...
    @property
    def converged(self) -> bool:
        ...
    @property
    def dv_rtn_mps(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (3,) refined burn, RTN at the burn [m/s]
        """
    @property
    def encounter(self) -> VerifiedEncounter:
        ...
    @property
    def iterations(self) -> int:
        """
        verified propagations beyond the first
        """
    @property
    def message(self) -> str:
        ...
class BurnVerifier:
    """
    Nonlinear verification and refinement of one conjunction's burns.
    """
    def evaluate(self, t_before_tca_s: typing.SupportsFloat | typing.SupportsIndex, dv_rtn_mps: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> VerifiedEncounter:
        """
        The encounter after dv_rtn_mps (RTN at the burn) t_before_tca_s seconds before TCA.
        """
    def refine(self, t_before_tca_s: typing.SupportsFloat | typing.SupportsIndex, dv_plan_rtn_mps: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], linear_slope: typing.SupportsFloat | typing.SupportsIndex) -> RefinedBurn:
        """
        Verifies and refines a planned burn (linear_slope: linear_violation_slope).
        """
class SeveralConjunctions:
    """
    Problems and TCA offsets of several conjunctions.
    """
    @property
    def problems(self) -> list[AvoidanceProblem]:
        ...
    @property
    def tca_offsets_s(self) -> list[float]:
        """
        TCA_i - earliest TCA [s]
        """
    @property
    def warnings(self) -> list[str]:
        ...
class RefinedSeveralBurn:
    """
    One burn for several conjunctions, verified and refined.
    """
    def miss_min_m(self) -> float:
        ...
    def pc_max(self) -> float:
        ...
    @property
    def converged(self) -> bool:
        ...
    @property
    def dv_rtn_mps(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (3,) refined burn [m/s]
        """
    @property
    def encounters(self) -> list[VerifiedEncounter]:
        """
        per conjunction
        """
    @property
    def iterations(self) -> int:
        ...
    @property
    def message(self) -> str:
        ...
class SeveralBurnVerifier:
    """
    One verifier per conjunction; refine() scales the burn until the largest verified Pc meets the threshold.
    """
    def __init__(self, dynamics: Dynamics, conjunctions: collections.abc.Sequence[Conjunction], hbr_m: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], requirement: AvoidanceRequirement, manoeuvring_object: typing.SupportsInt | typing.SupportsIndex, several: SeveralConjunctions, t_max_before_first_tca_s: typing.SupportsFloat | typing.SupportsIndex, options: VerificationOptions = ...) -> None:
        ...
    def __len__(self) -> int:
        ...
    def refine(self, t_before_first_tca_s: typing.SupportsFloat | typing.SupportsIndex, dv_plan_rtn_mps: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> RefinedSeveralBurn:
        ...
    def refine_aggregate(self, t_before_first_tca_s: typing.SupportsFloat | typing.SupportsIndex, dv_plan_rtn_mps: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], max_pc: typing.SupportsFloat | typing.SupportsIndex) -> RefinedSeveralBurn:
        """
        refine with the verified total risk 1 - prod(1 - Pc_i) brought to max_pc.
        """
    def refine_aggregate_with_execution_error(self, t_before_first_tca_s: typing.SupportsFloat | typing.SupportsIndex, dv_plan_rtn_mps: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], max_pc: typing.SupportsFloat | typing.SupportsIndex, error: ExecutionError) -> RefinedSeveralBurn:
        ...
    def refine_with_execution_error(self, t_before_first_tca_s: typing.SupportsFloat | typing.SupportsIndex, dv_plan_rtn_mps: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], error: ExecutionError) -> RefinedSeveralBurn:
        """
        refine with the burn's execution error in every verified Pc_i (a max_pc requirement; ExecutionError() gives refine exactly).
        """
def linear_violation_slope(problem: AvoidanceProblem, t_before_tca_s: typing.SupportsFloat | typing.SupportsIndex, dv_rtn_mps: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> float:
    """
    d violation / d s at s = 1 of the linear model for dv(s) = s dv (refine's slope).
    """
def make_transition_model(dynamics: Dynamics, conjunction: Conjunction, manoeuvring_object: typing.SupportsInt | typing.SupportsIndex, t_max_before_tca_s: typing.SupportsFloat | typing.SupportsIndex) -> LinearTransitionModel:
    """
    The linear model of the manoeuvring object (1 or 2) for burns up to t_max_before_tca_s [s] before TCA; pass it to AvoidanceProblem(..., model=...). j2 integrates the reference trajectory once (CVODE).
    """
def make_verifier(dynamics: Dynamics, conjunction: Conjunction, hbr_m: typing.SupportsFloat | typing.SupportsIndex, requirement: AvoidanceRequirement, manoeuvring_object: typing.SupportsInt | typing.SupportsIndex, t_max_before_tca_s: typing.SupportsFloat | typing.SupportsIndex, model: LinearTransitionModel = None, options: VerificationOptions = ...) -> BurnVerifier:
    """
    The verifier of the dynamics' burns (cw: verified under J2); a j2 model's reference trajectory is shared.
    """
def parse_dynamics(name: str) -> Dynamics:
    """
    'cw', 'kepler' or 'j2' to Dynamics.
    """
def plan_and_verify(problem: AvoidanceProblem, verifier: BurnVerifier, t_before_tca_s: typing.SupportsFloat | typing.SupportsIndex) -> tuple[AvoidanceBurn, RefinedBurn]:
    """
    (AvoidanceBurn, RefinedBurn): the exact linear plan at one burn time and its verification / refinement (RefinedBurn() with converged False when the plan failed).
    """
def several_conjunctions(conjunctions: collections.abc.Sequence[Conjunction], hbr_m: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], requirement: AvoidanceRequirement, manoeuvring_object: typing.SupportsInt | typing.SupportsIndex, dynamics: Dynamics = ..., t_max_before_first_tca_s: typing.SupportsFloat | typing.SupportsIndex = 86400.0) -> SeveralConjunctions:
    """
    One problem per conjunction (each map from its own CDM's TCA state) and their TCA offsets.
    """
class PcMethodConstraints:
    """
    The constraints of one Nc2D / Nc3D plan, of one conjunction or several (PcMethodSeveralConstraints is the same class): operations (trigger_pc, compared with the method's Pc before the burn, for several the largest or aggregate; blackout windows, for several in seconds before the earliest TCA), axis (a fixed thrust axis in RTN at the burn, normalised by the planner; None: any direction, for several the 2-D plan's direction) and error (the burn's 1-sigma execution error, for several mapped to each conjunction's TCA by its own map; ExecutionError(): executed exactly).
    """
    error: ExecutionError
    operations: OperationalConstraints
    def __init__(self, operations: OperationalConstraints = ..., axis: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] | None = None, error: ExecutionError = ...) -> None:
        ...
    @property
    def axis(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] | None:
        """
        (3,) RTN unit vector or None
        """
    @axis.setter
    def axis(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] | None) -> None:
        ...
class PcMethodSeveralBurn:
    """
    One burn for several conjunctions sized on each one's method: burn.conjunctions[i].pc_before / pc_after are conjunction i's method Pc (miss_* the 2-D model's); pc_before / pc_after the largest of them or, aggregate, 1 - prod(1 - Pc_i).
    """
    def __repr__(self) -> str:
        ...
    @property
    def burn(self) -> MultiAvoidanceBurn:
        ...
    @property
    def evaluations(self) -> int:
        ...
    @property
    def methods(self) -> list[str]:
        ...
    @property
    def pc_after(self) -> float:
        ...
    @property
    def pc_before(self) -> float:
        ...
class PcMethodSeveralConstrainedBurn(PcMethodSeveralBurn):
    """
    PcMethodSeveralBurn with pc_after_without_error: with an execution error and a burn, each Pc_i of the same burn without the error (burn.conjunctions[i].pc_after and pc_after include it); empty otherwise.
    """
    @property
    def pc_after_without_error(self) -> list[float]:
        ...
class SeveralExecutionErrorOptions:
    """
    Settings of SeveralExecutionErrorPlanner.
    """
    def __init__(self) -> None:
        ...
    def validate(self) -> None:
        ...
    @property
    def axis_scan_ratio(self) -> float:
        """
        scan factor of each side's ray with a fixed axis
        """
    @axis_scan_ratio.setter
    def axis_scan_ratio(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def search(self) -> ExecutionErrorOptions:
        """
        the rays and the multistart over directions
        """
    @search.setter
    def search(self, arg0: ExecutionErrorOptions) -> None:
        ...
class SeveralExecutionErrorBurn(AggregateAvoidanceBurn):
    """
    A several-conjunction burn whose conjunctions[i].pc_after (and pc_aggregate_after) include the burn's execution error.
    """
    def pc_after_without_error_max(self) -> float:
        ...
    def pc_aggregate_after_without_error(self) -> float:
        ...
    @property
    def dv_without_error_mps(self) -> float:
        """
        |dv| of the error-free plan at the same time [m/s] (NaN if it failed)
        """
    @property
    def pc_after_without_error(self) -> list[float]:
        """
        Pc_i with the CDM covariance alone (empty without a burn)
        """
    @property
    def rays(self) -> int:
        ...
class SeveralExecutionErrorPlanner:
    """
    One burn for several conjunctions of one manoeuvring object with the burn's execution error in every 2-D Pc_i (each mapped by its own transition map at its own lead time); max_i Pc_i <= max_pc or, with options.aggregate, 1 - prod(1 - Pc_i) <= max_pc. A multistart over directions (or the two signs of options.axis): status uncertified when found.
    """
    def __init__(self, conjunctions: collections.abc.Sequence[Conjunction], hbr_m: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], max_pc: typing.SupportsFloat | typing.SupportsIndex, manoeuvring_object: typing.SupportsInt | typing.SupportsIndex, options: AggregatePcOptions, error: ExecutionError, search: SeveralExecutionErrorOptions = ...) -> None:
        ...
    def __len__(self) -> int:
        ...
    def error(self) -> ExecutionError:
        ...
    def error_free(self) -> AggregatePcPlanner:
        ...
    def max_pc(self) -> float:
        ...
    def pc_after(self, t_before_first_tca_s: typing.SupportsFloat | typing.SupportsIndex, dv_rtn_mps: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> list[float]:
        """
        Pc_i with the execution error of dv [m/s] (RTN at the burn), in order.
        """
    def plan_at(self, t_before_first_tca_s: typing.SupportsFloat | typing.SupportsIndex) -> SeveralExecutionErrorBurn:
        """
        The least burn found t [s] before the earliest TCA: uncertified, not_needed or failed (see message).
        """
    def requirement_pc(self, pc: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> float:
        """
        max_i pc_i, or 1 - prod(1 - pc_i) with options.aggregate.
        """
    def shortest_period_s(self) -> float:
        ...
    def unburnt(self, t_before_first_tca_s: typing.SupportsFloat | typing.SupportsIndex) -> SeveralExecutionErrorBurn:
        ...
def burn_state_covariance_at_tca(problem: AvoidanceProblem, conjunction: Conjunction, t_before_tca_s: typing.SupportsFloat | typing.SupportsIndex, dv_rtn_mps: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], error: ExecutionError) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]:
    """
    (6, 6) G C_dv G^T [m^2, m^2/s, m^2/s^2], inertial at TCA: the manoeuvring object's state covariance from the burn's execution error, G = [M B(t); M D(t)] the impulse's map (M its RTN-to-inertial rotation at TCA).
    """
def pc_after_burn_with_error(problem: AvoidanceProblem, conjunction: Conjunction, method: str, t_before_tca_s: typing.SupportsFloat | typing.SupportsIndex, dv_rtn_mps: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], error: ExecutionError) -> tuple[float, bool]:
    """
    (pc, converged): the method's ('nc2d', 'nc3d') Pc after the burn dv_rtn_mps [m/s] (RTN at the burn) with burn_state_covariance_at_tca added to the manoeuvring object's covariance. InvalidArgument for '2d' (pc_with_execution_error) or a bad error.
    """
def plan_pc_method_axis_burn(problem: AvoidanceProblem, conjunction: Conjunction, method: str, t_before_tca_s: typing.SupportsFloat | typing.SupportsIndex, axis_rtn: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> PcMethodBurn:
    """
    The burn s * axis_rtn [m/s] (RTN at the burn, t_before_tca_s [s] before TCA) of least |s| found bringing the method's ('nc2d', 'nc3d') Pc to the problem's max_pc, without execution error: status uncertified (the crossing on each side of s = 0 by doubling then the Illinois method, not a proven minimum) or failed. InvalidArgument for '2d' (FixedAxisPlanner is exact), a zero axis or a miss requirement.
    """
def plan_pc_method_constrained_burn(problem: AvoidanceProblem, conjunction: Conjunction, method: str, t_before_tca_s: typing.SupportsFloat | typing.SupportsIndex, constraints: PcMethodConstraints) -> PcMethodBurn:
    """
    The 'nc2d' / 'nc3d' plan t_before_tca_s [s] before TCA under `constraints`: status blackout (pc_before and pc_after NaN, not evaluated), not_needed (the method's Pc before at or below the trigger), uncertified (a burn, RTN at the burn [m/s]; with an execution error pc_after includes it and pc_after_without_error is the Pc of the same burn without it) or failed. InvalidArgument for '2d', a miss requirement, or a bad axis, error, trigger or blackout.
    """
def plan_pc_method_several_burn(planner: MultiConjunctionPlanner, conjunctions: collections.abc.Sequence[Conjunction], methods: collections.abc.Sequence[str], t_before_first_tca_s: typing.SupportsFloat | typing.SupportsIndex, aggregate: bool = False) -> PcMethodSeveralBurn:
    """
    The burn t [s] before the earliest TCA along the 2-D several-conjunction plan's direction, scaled to the first crossing of max_i Pc_i <= max_pc (aggregate: 1 - prod(1 - Pc_i) <= max_pc), Pc_i conjunction i's method ('2d', 'nc2d', 'nc3d'). conjunctions[i] is the one planner's problem i was built from. Status uncertified, not_needed or failed (never raises for a numerical failure).
    """
def plan_pc_method_several_constrained_burn(planner: MultiConjunctionPlanner, conjunctions: collections.abc.Sequence[Conjunction], methods: collections.abc.Sequence[str], t_before_first_tca_s: typing.SupportsFloat | typing.SupportsIndex, aggregate: bool = False, constraints: PcMethodConstraints = ...) -> PcMethodSeveralConstrainedBurn:
    """
    plan_pc_method_several_burn under `constraints`: status blackout (not evaluated), not_needed (the largest or aggregate method Pc before at or below the trigger), uncertified (a burn; with an axis the nearer end of the violating interval along +-axis; with an execution error each Pc_i includes it) or failed. InvalidArgument for an execution error with a '2d' method, a zero axis or a target above the trigger.
    """
