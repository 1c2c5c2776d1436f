"""
The test cases of Wang & Schaub (2009), SI units.
"""
from __future__ import annotations
import cavoid._cavoid
__all__: list[str] = ['eq62_default_d_m', 'eq62_r_s_m', 'eq62_state', 'eq64_pair', 'eq64_request', 'eq65_state', 'eq67_state']
def eq62_state(d_m: float) -> cavoid._cavoid.TwoCraftState:
    """
    Eq. (62): craft 2 at (20, d, 0) m.
    """
def eq64_pair() -> cavoid._cavoid.ChargedPair:
    """
    Eq. (64): two 50 kg craft, k_c = 8.99e9.
    """
def eq64_request(mu_I_m3ps2: float = -0.01, branch: cavoid._cavoid.ScheduleBranch = ...) -> cavoid._cavoid.ScheduleRequest:
    """
    Eq. (64): r_o = 15 m, r_s = 7 m, gamma = 1.
    """
def eq65_state() -> cavoid._cavoid.TwoCraftState:
    """
    Eq. (65): d = 3 m at 0.02 m/s.
    """
def eq67_state() -> cavoid._cavoid.TwoCraftState:
    """
    Eq. (67): d = 6 m at 0.03 m/s.
    """
eq62_default_d_m: float = 1.0
eq62_r_s_m: float = 5.0
