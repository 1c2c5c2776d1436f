"""The README's Python example runs as written from the repository root (issue 16): the
```python block of README.md is executed with the current directory at the root of the
checkout, against the installed cavoid package, and its first printed value is the Pc the
README's comment states."""

import contextlib
import io
import pathlib
import re

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
# The README's comment gives the Pc to 5 significant digits ("1.5591e-3"): half a unit of
# the 5th digit, relative.
README_PC = 1.5591e-3
README_PC_REL = 0.5e-4 / 1.5591


def readme_python_block():
    blocks = re.findall(r"^```python\n(.*?)^```", (ROOT / "README.md").read_text(), re.M | re.S)
    assert len(blocks) == 1, "README.md should have exactly one ```python block"
    return blocks[0]


def test_readme_python_example_runs_from_the_repository_root(monkeypatch):
    monkeypatch.chdir(ROOT)
    printed = io.StringIO()
    with contextlib.redirect_stdout(printed):
        exec(compile(readme_python_block(), "README.md (python block)", "exec"), {"__name__": "readme"})
    lines = printed.getvalue().splitlines()
    assert len(lines) >= 3, printed.getvalue()
    assert float(lines[0]) == pytest.approx(README_PC, rel=README_PC_REL)
