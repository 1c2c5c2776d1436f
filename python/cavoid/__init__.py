"""cavoid: spacecraft collision-avoidance manoeuvre planning.

Python bindings of the C++ library (Gavigan 2013 impulsive Clohessy-Wiltshire box exit;
Wang & Schaub 2009 electrostatic three-phase charge schedule). SI units (m, s, kg, C)
unless a name says otherwise; the CW / RTN frame is x radial, y in-track, z cross-track.
NumPy arrays in and out; bad input raises InvalidArgument (a ValueError), valid input
without a solution NoSolution, non-convergence ConvergenceError, all cavoid.Error.
"""

from ._cavoid import *  # noqa: F401,F403
from ._cavoid import __version__, constants, wang_schaub  # noqa: F401
