#!/usr/bin/env python3
"""Regenerates the type stubs python/cavoid/{_cavoid,constants,wang_schaub}.pyi from the
built extension with pybind11-stubgen (pip install pybind11-stubgen), then makes them
stand alone: the exception classes are written out instead of imported from `cavoid`,
and the timing helpers (_bench) are left out. Run after changing a binding:

    PYTHONPATH=<build>/python python python/generate_stubs.py

python/tests/test_stubs.py fails when a bound name is missing from the stubs.
"""

import pathlib
import re
import subprocess
import sys
import tempfile

HERE = pathlib.Path(__file__).resolve().parent / "cavoid"

EXCEPTIONS = '''class Error(Exception):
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
'''


# Names bound as aliases of other objects (m.attr(...) = ...), which pybind11-stubgen lists
# in __all__ but does not write out.
ALIASES = '''
SolveStatus: type[PlanStatus] = PlanStatus
PcMethodSeveralConstraints: type[PcMethodConstraints] = PcMethodConstraints
AvoidanceStatus: type[PlanStatus] = PlanStatus
optimize_mu_I: typing.Callable[..., MuIOptimum] = optimise_mu_I
'''


def main():
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([sys.executable, "-m", "pybind11_stubgen", "cavoid._cavoid", "-o", out,
                        "--numpy-array-use-type-var"], check=True)
        generated = pathlib.Path(out) / "cavoid" / "_cavoid"
        main_stub = (generated / "__init__.pyi").read_text()
        main_stub = re.sub(r"^from cavoid import \w+\n", "", main_stub, flags=re.M)
        main_stub = main_stub.replace("from . import _bench\n", "")
        main_stub = main_stub.replace("__all__: list[str]", EXCEPTIONS + "__all__: list[str]", 1)
        (HERE / "_cavoid.pyi").write_text(main_stub + ALIASES)
        for sub in ("constants", "wang_schaub"):
            (HERE / f"{sub}.pyi").write_text((generated / f"{sub}.pyi").read_text())


if __name__ == "__main__":
    main()
